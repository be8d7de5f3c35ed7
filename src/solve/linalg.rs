//! Symmetric positive-definite solves (Cholesky) for the LM normal equations, row-major (lower
//! triangle), buffers owned by the caller: dense, and over a profile (each row's non-zeros
//! from a first column on), where the LM's system is sparse (`solve::lm`).

/// Dot product with four independent accumulators, so the compiler can vectorise it (a
/// single running sum is a dependency chain it may not reorder).
#[inline]
fn dot(x: &[f64], y: &[f64]) -> f64 {
    let mut acc = [0.0f64; 4];
    let (xc, yc) = (x.chunks_exact(4), y.chunks_exact(4));
    let (xr, yr) = (xc.remainder(), yc.remainder());
    for (a, b) in xc.zip(yc) {
        for k in 0..4 {
            acc[k] += a[k] * b[k];
        }
    }
    let mut s = (acc[0] + acc[1]) + (acc[2] + acc[3]);
    for (a, b) in xr.iter().zip(yr) {
        s += a * b;
    }
    s
}

/// Four dot products of rows `r0..r3` with `x` (over `x`'s length), sharing the loads of `x`.
#[inline(always)]
fn dot4(r0: &[f64], r1: &[f64], r2: &[f64], r3: &[f64], x: &[f64]) -> [f64; 4] {
    let n = x.len();
    let m = n & !3;
    let (r0, r1, r2, r3) = (&r0[..n], &r1[..n], &r2[..n], &r3[..n]);
    let mut a0 = [0.0f64; 4];
    let mut a1 = [0.0f64; 4];
    let mut a2 = [0.0f64; 4];
    let mut a3 = [0.0f64; 4];
    for ((((xc, c0), c1), c2), c3) in x[..m]
        .chunks_exact(4)
        .zip(r0[..m].chunks_exact(4))
        .zip(r1[..m].chunks_exact(4))
        .zip(r2[..m].chunks_exact(4))
        .zip(r3[..m].chunks_exact(4))
    {
        for l in 0..4 {
            a0[l] += c0[l] * xc[l];
            a1[l] += c1[l] * xc[l];
            a2[l] += c2[l] * xc[l];
            a3[l] += c3[l] * xc[l];
        }
    }
    let h = |a: [f64; 4]| (a[0] + a[1]) + (a[2] + a[3]);
    let mut s = [h(a0), h(a1), h(a2), h(a3)];
    for k in m..n {
        let xv = x[k];
        s[0] += r0[k] * xv;
        s[1] += r1[k] * xv;
        s[2] += r2[k] * xv;
        s[3] += r3[k] * xv;
    }
    s
}

/// Solve `a · x = b` in place for a symmetric positive-definite `n × n` matrix `a` (row-major;
/// only its lower triangle is read, and it is overwritten by its Cholesky factor). `b` becomes
/// `x`. Returns false if `a` is not positive definite (the caller raises the damping and tries
/// again).
pub fn cholesky_solve(a: &mut [f64], b: &mut [f64], n: usize) -> bool {
    assert_eq!(a.len(), n * n);
    assert_eq!(b.len(), n);
    for j in 0..n {
        // Row j of L so far, and the rows below it whose column j this step computes.
        let (head, tail) = a.split_at_mut((j + 1) * n);
        let rj = &mut head[j * n..];
        let d = rj[j] - dot(&rj[..j], &rj[..j]);
        if d <= 0.0 || !d.is_finite() {
            return false;
        }
        let d = d.sqrt();
        rj[j] = d;
        let inv = 1.0 / d;
        let rj = &rj[..j];
        // Four rows at a time share the loads of row j.
        let mut quads = tail.chunks_exact_mut(4 * n);
        for quad in &mut quads {
            let (r0, rest) = quad.split_at_mut(n);
            let (r1, rest) = rest.split_at_mut(n);
            let (r2, r3) = rest.split_at_mut(n);
            let s = dot4(r0, r1, r2, r3, rj);
            r0[j] = (r0[j] - s[0]) * inv;
            r1[j] = (r1[j] - s[1]) * inv;
            r2[j] = (r2[j] - s[2]) * inv;
            r3[j] = (r3[j] - s[3]) * inv;
        }
        for r in quads.into_remainder().chunks_exact_mut(n) {
            r[j] = (r[j] - dot(&r[..j], rj)) * inv;
        }
    }
    // L y = b, then Lᵀ x = y (both over rows of L).
    for i in 0..n {
        let row = &a[i * n..i * n + i + 1];
        b[i] = (b[i] - dot(&row[..i], &b[..i])) / row[i];
    }
    for i in (0..n).rev() {
        let row = &a[i * n..i * n + i + 1];
        let x = b[i] / row[i];
        b[i] = x;
        for (bk, &l) in b[..i].iter_mut().zip(&row[..i]) {
            *bk -= l * x;
        }
    }
    true
}

/// [`cholesky_solve`] over a profile: row `i` of `a` may be non-zero only in columns
/// `start[i]..=i` (`start[i] ≤ i`), and only those are read or written. Cholesky's fill stays
/// inside the profile (George & Liu, *Computer Solution of Large Sparse Positive Definite
/// Systems*, 1981, ch. 4), so no other entry of the factor is needed.
///
/// Column by column, as [`cholesky_solve`]: the entries of column `j` are independent of each
/// other, so the rows whose profile reaches it are computed four at a time, one division per
/// column.
pub fn profile_cholesky_solve(a: &mut [f64], b: &mut [f64], start: &[usize]) -> bool {
    let n = start.len();
    assert_eq!(a.len(), n * n);
    assert_eq!(b.len(), n);
    if let Some(i) = (0..n).find(|&i| start[i] > i) {
        panic!("profile row {i} starts at column {}", start[i]);
    }
    for j in 0..n {
        let sj = start[j];
        let rj = &a[j * n + sj..j * n + j];
        let d = a[j * n + j] - dot(rj, rj);
        if d <= 0.0 || !d.is_finite() {
            return false;
        }
        let d = d.sqrt();
        a[j * n + j] = d;
        let inv = 1.0 / d;
        // The rows below whose profile reaches column j; those starting at or before row j's
        // start share its range of columns, four at a time.
        let (mut quad, mut k) = ([0usize; 4], 0);
        for (r, &sr) in start.iter().enumerate().skip(j + 1) {
            if sr > j {
                continue;
            }
            if sr > sj {
                column_entry(a, n, r, j, sr, inv);
                continue;
            }
            quad[k] = r;
            k += 1;
            if k == 4 {
                column_entries4(a, n, quad, j, sj, inv);
                k = 0;
            }
        }
        for &r in &quad[..k] {
            column_entry(a, n, r, j, sj, inv);
        }
    }
    // L y = b, then Lᵀ x = y (both over rows of L, inside the profile).
    for i in 0..n {
        let (si, row) = (start[i], &a[i * n..i * n + i + 1]);
        b[i] = (b[i] - dot(&row[si..i], &b[si..i])) / row[i];
    }
    for i in (0..n).rev() {
        let (si, row) = (start[i], &a[i * n..i * n + i + 1]);
        let x = b[i] / row[i];
        b[i] = x;
        for (bk, &l) in b[si..i].iter_mut().zip(&row[si..i]) {
            *bk -= l * x;
        }
    }
    true
}

/// L[r][j] from rows `r` and `j` of L over columns `lo..j`.
#[inline]
fn column_entry(a: &mut [f64], n: usize, r: usize, j: usize, lo: usize, inv: f64) {
    let s = dot(&a[r * n + lo..r * n + j], &a[j * n + lo..j * n + j]);
    a[r * n + j] = (a[r * n + j] - s) * inv;
}

/// [`column_entry`] for four rows, sharing the loads of row `j`.
#[inline]
fn column_entries4(a: &mut [f64], n: usize, rows: [usize; 4], j: usize, lo: usize, inv: f64) {
    let row = |r: usize| &a[r * n + lo..r * n + j];
    let s = dot4(
        row(rows[0]),
        row(rows[1]),
        row(rows[2]),
        row(rows[3]),
        row(j),
    );
    for (r, s) in rows.into_iter().zip(s) {
        a[r * n + j] = (a[r * n + j] - s) * inv;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_spd_and_refuses_indefinite() {
        // A = [[4, 2], [2, 3]], b = [2, 1] → x = [0.5, 0].
        let mut a = vec![4.0, 2.0, 2.0, 3.0];
        let mut b = vec![2.0, 1.0];
        assert!(cholesky_solve(&mut a, &mut b, 2));
        assert!((b[0] - 0.5).abs() < 1e-12 && b[1].abs() < 1e-12);
        let mut a = vec![1.0, 2.0, 2.0, 1.0];
        let mut b = vec![1.0, 1.0];
        assert!(!cholesky_solve(&mut a, &mut b, 2));
    }

    fn rng(mut seed: u64) -> impl FnMut() -> f64 {
        move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        }
    }

    #[test]
    fn profile_solve_matches_the_dense_one_and_reads_only_the_profile() {
        let mut rnd = rng(0x9e37_79b9_7f4a_7c15);
        for n in [1, 2, 5, 17, 69] {
            // A random profile, and A = L·Lᵀ for a random L inside it (its product stays
            // inside the profile).
            let start: Vec<usize> = (0..n)
                .map(|i| (((i as f64) * (rnd() + 0.5)) as usize).min(i))
                .collect();
            let mut l = vec![0.0; n * n];
            for i in 0..n {
                for j in start[i]..i {
                    l[i * n + j] = rnd();
                }
                l[i * n + i] = 1.0 + rnd().abs();
            }
            let mut a = vec![0.0; n * n];
            for i in 0..n {
                for j in 0..n {
                    a[i * n + j] = (0..n).map(|k| l[i * n + k] * l[j * n + k]).sum();
                }
            }
            let b: Vec<f64> = (0..n).map(|_| rnd()).collect();
            let (mut dense, mut x) = (a.clone(), b.clone());
            assert!(cholesky_solve(&mut dense, &mut x, n));
            // Outside the profile (and above the diagonal) may not be read: poison it.
            let mut p = a.clone();
            for i in 0..n {
                for j in (0..start[i]).chain(i + 1..n) {
                    p[i * n + j] = f64::NAN;
                }
            }
            let mut y = b.clone();
            assert!(profile_cholesky_solve(&mut p, &mut y, &start), "n = {n}");
            for i in 0..n {
                assert!(
                    (x[i] - y[i]).abs() < 1e-9,
                    "n = {n} x[{i}]: {} vs {}",
                    x[i],
                    y[i]
                );
            }
        }
        let (mut a, mut b) = (vec![1.0, 2.0, 2.0, 1.0], vec![1.0, 1.0]);
        assert!(!profile_cholesky_solve(&mut a, &mut b, &[0, 0]));
    }

    #[test]
    fn solves_normal_equations_of_every_size_up_to_the_lm_system() {
        // JᵀJ + damping from a pseudo-random J: the rows come four at a time and the dot
        // products four lanes at a time, so cover every remainder.
        let mut rnd = rng(0x2545_f491_4f6c_dd1d);
        for n in (1..=12).chain([77, 78, 79]) {
            let rows = 2 * n + 3;
            let j: Vec<f64> = (0..rows * n).map(|_| rnd()).collect();
            let mut a = vec![0.0; n * n];
            for r in 0..rows {
                for p in 0..n {
                    for q in 0..n {
                        a[p * n + q] += j[r * n + p] * j[r * n + q];
                    }
                }
            }
            for i in 0..n {
                a[i * n + i] += 1e-3;
            }
            let b: Vec<f64> = (0..n).map(|_| rnd()).collect();
            // Only the lower triangle may be read: poison the upper one.
            let mut f = a.clone();
            for p in 0..n {
                for q in p + 1..n {
                    f[p * n + q] = f64::NAN;
                }
            }
            let mut x = b.clone();
            assert!(cholesky_solve(&mut f, &mut x, n), "n = {n}");
            for i in 0..n {
                let ax: f64 = (0..n).map(|k| a[i * n + k] * x[k]).sum();
                assert!(
                    (ax - b[i]).abs() < 1e-9,
                    "n = {n} row {i}: {ax} vs {}",
                    b[i]
                );
            }
        }
    }
}
