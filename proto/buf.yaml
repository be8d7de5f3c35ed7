# buf configuration for the wire contract: `buf lint` from this directory (or `buf lint proto`).
version: v2
lint:
  use:
    - STANDARD
  except:
    # The service keeps its published name, `interfacerays.v1.Retargeter`, not `...Service`.
    - SERVICE_SUFFIX
breaking:
  use:
    - FILE
