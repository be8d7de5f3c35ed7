"""Copy ONNX Runtime's native library (and its licence files) out of the PyPI wheel.

Used by the Dockerfile's `ort` stage:  python extract-ort.py VERSION WHEEL_DIR OUT_DIR
The wheel is only unpacked, never imported. Writes OUT_DIR/lib/libonnxruntime.so.VERSION with the
SONAME link libonnxruntime.so.1 and the dev link libonnxruntime.so, plus OUT_DIR/LICENSE and
OUT_DIR/ThirdPartyNotices.txt.
"""

import glob
import os
import sys
import zipfile


def main(version: str, wheel_dir: str, out: str) -> None:
    wheels = glob.glob(os.path.join(wheel_dir, f"onnxruntime-{version}-*.whl"))
    if len(wheels) != 1:
        sys.exit(f"expected one onnxruntime {version} wheel in {wheel_dir}, found {wheels}")
    lib = f"libonnxruntime.so.{version}"
    members = {
        f"onnxruntime/capi/{lib}": os.path.join(out, "lib", lib),
        "onnxruntime/LICENSE": os.path.join(out, "LICENSE"),
        "onnxruntime/ThirdPartyNotices.txt": os.path.join(out, "ThirdPartyNotices.txt"),
    }
    os.makedirs(os.path.join(out, "lib"), exist_ok=True)
    with zipfile.ZipFile(wheels[0]) as z:
        for name, dest in members.items():
            with z.open(name) as src, open(dest, "wb") as dst:
                dst.write(src.read())
    os.chmod(members[f"onnxruntime/capi/{lib}"], 0o644)
    os.symlink(lib, os.path.join(out, "lib", "libonnxruntime.so.1"))  # the library's SONAME
    os.symlink("libonnxruntime.so.1", os.path.join(out, "lib", "libonnxruntime.so"))
    print(f"extracted {lib} from {os.path.basename(wheels[0])}")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
