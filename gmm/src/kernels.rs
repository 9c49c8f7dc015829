//! The O(N·d²) inner loops of EM and k-means, over feature-major data ([`Columns`]:
//! one row of N samples per coordinate) so that the sample index runs along SIMD lanes.
//!
//! Why fused loops rather than a general matrix product: both big products are
//! triangular or symmetric (U = L⁻¹ applied to every sample in the E-step, the
//! weighted scatter in the M-step), d is small (24 muscles), and each product is
//! followed by an elementwise step (squared norms, weighting) that a fused loop does
//! while the block is still in registers. That halves the flops and skips the
//! intermediate N×d matrices a gemm call needs.
//!
//! Determinism: every output element is computed by one fixed sequence of
//! operations, whatever the register blocking: `mul_add` (IEEE fused, so the same
//! bits with or without hardware FMA) and sums over samples split into [`LANES`]
//! partial sums combined in a fixed tree. The AVX-512, AVX2 and baseline builds of
//! each kernel therefore give bit-identical results (tested below), so a fit does not
//! depend on the CPU's instruction set; only `ln` comes from the system's libm.

// The kernels index lanes, rows and groups by position on purpose: written as
// fixed-count index loops over small arrays, LLVM turns them into SIMD registers.
#![allow(clippy::needless_range_loop)]

/// Samples per partial sum in reductions over samples; fixed, as it sets the bits.
pub const LANES: usize = 8;
/// Samples are padded to a multiple of the largest sample block (4 lane groups).
const BLOCK: usize = 4 * LANES;
/// Coordinates per register block; `d` is padded to a multiple of it.
const ROWS: usize = 4;

/// Instruction sets a kernel can be built for; chosen once per call at run time.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Level {
    Baseline,
    Avx2,
    Avx512,
}

/// The best level this CPU supports.
pub fn level() -> Level {
    #[cfg(target_arch = "x86_64")]
    {
        if is_x86_feature_detected!("avx512f") && is_x86_feature_detected!("fma") {
            return Level::Avx512;
        }
        if is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma") {
            return Level::Avx2;
        }
    }
    Level::Baseline
}

/// Defines `name(args)` running the body built for the best level, and
/// `name_at(level, args)` for a given (supported) level, which the tests compare.
/// The body is generic over `G`, the lane groups per sample block: 4 with AVX-512's
/// 32 registers, 1 otherwise. Blocking never changes what is summed in which order.
macro_rules! kernel {
    ($(#[$meta:meta])* pub fn $name:ident / $name_at:ident ($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)? $body:block) => {
        $(#[$meta])*
        pub fn $name($($arg: $ty),*) $(-> $ret)? {
            $name_at(level(), $($arg),*)
        }

        /// As the function without `_at`, built for `level`, which must be supported.
        #[allow(unreachable_code, unused_variables)]
        pub fn $name_at(level: Level, $($arg: $ty),*) $(-> $ret)? {
            #[inline(always)]
            fn body<const G: usize>($($arg: $ty),*) $(-> $ret)? $body
            #[cfg(target_arch = "x86_64")]
            {
                #[target_feature(enable = "avx512f,avx2,fma")]
                fn avx512($($arg: $ty),*) $(-> $ret)? { body::<4>($($arg),*) }
                #[target_feature(enable = "avx2,fma")]
                fn avx2($($arg: $ty),*) $(-> $ret)? { body::<1>($($arg),*) }
                match level {
                    Level::Avx512 => {
                        assert!(is_x86_feature_detected!("avx512f") && is_x86_feature_detected!("fma"));
                        // SAFETY: the CPU has the features, checked just above.
                        return unsafe { avx512($($arg),*) };
                    }
                    Level::Avx2 => {
                        assert!(is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma"));
                        // SAFETY: as above.
                        return unsafe { avx2($($arg),*) };
                    }
                    Level::Baseline => {}
                }
            }
            body::<1>($($arg),*)
        }
    };
}

/// Data held feature-major and zero-padded: `data[b * np + i]` is coordinate `b` of
/// sample `i`, for `b < dp`, `i < np`; coordinates ≥ d and samples ≥ n are zero.
#[derive(Debug, Clone)]
pub struct Columns {
    pub d: usize,
    pub n: usize,
    pub dp: usize,
    pub np: usize,
    pub data: Vec<f64>,
}

impl Columns {
    /// From `n` row-major rows of `d` values.
    pub fn from_rows(x: &[f64], n: usize, d: usize) -> Self {
        assert_eq!(x.len(), n * d);
        let mut np = n.div_ceil(BLOCK) * BLOCK;
        if np > 0 && np.is_multiple_of(256) {
            // A row stride of a multiple of 2 KiB maps a sample block's rows onto a few
            // L1 sets, which then evict each other; one more block spreads them out.
            np += BLOCK;
        }
        let dp = padded_dim(d);
        let mut data = vec![0.0; dp * np];
        for (i, row) in x.chunks_exact(d.max(1)).enumerate().take(n) {
            for (b, &v) in row.iter().enumerate() {
                data[b * np + i] = v;
            }
        }
        Columns { d, n, dp, np, data }
    }

    pub fn row(&self, b: usize) -> &[f64] {
        &self.data[b * self.np..(b + 1) * self.np]
    }
}

/// `d` rounded up to the register block.
pub fn padded_dim(d: usize) -> usize {
    d.div_ceil(ROWS) * ROWS
}

/// LANES values processed as one: each operation is LANES independent scalar
/// operations in straight-line code, which LLVM turns into one SIMD instruction
/// (one zmm register with AVX-512, two ymm with AVX2).
#[derive(Clone, Copy)]
struct V([f64; LANES]);

impl V {
    const ZERO: V = V([0.0; LANES]);

    #[inline(always)]
    fn splat(v: f64) -> V {
        V([v; LANES])
    }

    #[inline(always)]
    fn load(s: &[f64], at: usize) -> V {
        V(s[at..at + LANES].try_into().expect("in bounds"))
    }

    #[inline(always)]
    fn store(self, s: &mut [f64], at: usize) {
        s[at..at + LANES].copy_from_slice(&self.0);
    }

    #[inline(always)]
    fn zip(self, o: V, f: impl Fn(f64, f64) -> f64) -> V {
        let mut out = [0.0; LANES];
        for l in 0..LANES {
            out[l] = f(self.0[l], o.0[l]);
        }
        V(out)
    }

    /// self·b + c, fused.
    #[inline(always)]
    fn mul_add(self, b: V, c: V) -> V {
        let mut out = [0.0; LANES];
        for l in 0..LANES {
            out[l] = self.0[l].mul_add(b.0[l], c.0[l]);
        }
        V(out)
    }

    #[inline(always)]
    fn add(self, o: V) -> V {
        self.zip(o, |a, b| a + b)
    }

    #[inline(always)]
    fn sub(self, o: V) -> V {
        self.zip(o, |a, b| a - b)
    }

    #[inline(always)]
    fn mul(self, o: V) -> V {
        self.zip(o, |a, b| a * b)
    }

    #[inline(always)]
    fn div(self, o: V) -> V {
        self.zip(o, |a, b| a / b)
    }

    #[inline(always)]
    fn max(self, o: V) -> V {
        self.zip(o, |a, b| if a > b { a } else { b })
    }

    /// The lane partial sums combined in one fixed order. Kept out of line: seeing
    /// this pairwise tree, LLVM's SLP vectoriser would build the whole accumulation
    /// loop two lanes wide.
    #[inline(never)]
    fn sum(self) -> f64 {
        let v = self.0;
        ((v[0] + v[1]) + (v[2] + v[3])) + ((v[4] + v[5]) + (v[6] + v[7]))
    }

    /// [`exp_nonpositive`] lane by lane, each step one vector operation.
    #[inline(always)]
    fn exp_nonpositive(self) -> V {
        let t = self.mul_add(V::splat(std::f64::consts::LOG2_E), V::splat(ROUND));
        let k = t.sub(V::splat(ROUND));
        let r = k.mul_add(V::splat(-LN2_LO), k.mul_add(V::splat(-LN2_HI), self));
        let mut p = V::splat(EXP_TAYLOR[0]);
        for &c in &EXP_TAYLOR[1..] {
            p = p.mul_add(r, V::splat(c));
        }
        let mut out = [0.0; LANES];
        for l in 0..LANES {
            let scale = f64::from_bits(t.0[l].to_bits().wrapping_sub(ROUND.to_bits()).wrapping_add(1023) << 52);
            out[l] = if self.0[l] < -708.0 { 0.0 } else { p.0[l] * scale };
        }
        V(out)
    }
}

/// ln 2 split as fdlibm does: the high part has 11 trailing zero bits, so k·LN2_HI
/// is exact for every k the range reduction meets.
const LN2_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
const LN2_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76);
/// 1.5·2⁵²: adding it rounds to an integer kept in the low mantissa bits.
const ROUND: f64 = 6_755_399_441_055_744.0;
/// 1/12!, 1/11!, …, 1/1!, 1/0!: Horner's order.
const EXP_TAYLOR: [f64; 13] = [
    1.0 / 479_001_600.0,
    1.0 / 39_916_800.0,
    1.0 / 3_628_800.0,
    1.0 / 362_880.0,
    1.0 / 40_320.0,
    1.0 / 5_040.0,
    1.0 / 720.0,
    1.0 / 120.0,
    1.0 / 24.0,
    1.0 / 6.0,
    0.5,
    1.0,
    1.0,
];

/// e^x for x ≤ 0, within 2 ulp, written so it vectorises (no table, no branch):
/// x = k ln 2 + r with |r| ≤ ln 2 / 2, e^r by its degree-12 Taylor polynomial
/// (truncation < 2e-16 relative), 2^k assembled in the exponent bits. For x < −708
/// (results below about 3e-308, the bottom of the normal range) it returns zero: as
/// responsibilities such values are below anything the M-step can resolve.
pub fn exp_nonpositive(x: f64) -> f64 {
    V::splat(x).exp_nonpositive().0[0]
}

kernel! {
    /// E-step: `out[k·np + i] = base_k − ½‖U_k·x_i − U_k·μ_k‖²` for every component k
    /// and (padded) sample i, the form scikit-learn uses (X·U − μ·U). `prec` holds the
    /// U_k (dp × dp row-major, lower triangular, zero above the diagonal and in the
    /// padding), `means` the μ_k (dp each, zero-padded), `bases` the base_k. All
    /// components are done per sample block, while the block is in L1.
    pub fn weighted_log_densities / weighted_log_densities_at(x: &Columns, prec: &[f64], means: &[f64], bases: &[f64], out: &mut [f64]) {
        let (dp, np, p) = (x.dp, x.np, bases.len());
        assert!(prec.len() == p * dp * dp && means.len() == p * dp && out.len() == p * np && np.is_multiple_of(G * LANES));
        // Plain loops, not iterator adaptors: a closure LLVM declines to inline would be
        // built without this kernel's target features (and call a software fma).
        let mut c = vec![0.0; p * dp];
        for k in 0..p {
            for a in 0..dp {
                for b in 0..dp {
                    c[k * dp + a] = prec[(k * dp + a) * dp + b].mul_add(means[k * dp + b], c[k * dp + a]);
                }
            }
        }
        // Each U's lower triangle by row blocks, each column's ROWS entries together, so
        // the inner loop walks two slices in step.
        let per = dp * (dp + ROWS) / 2;
        let mut packed = Vec::with_capacity(p * per);
        for k in 0..p {
            for a0 in (0..dp).step_by(ROWS) {
                for b in 0..a0 + ROWS {
                    for r in 0..ROWS {
                        packed.push(prec[(k * dp + a0 + r) * dp + b]);
                    }
                }
            }
        }
        for i0 in (0..np).step_by(G * LANES) {
            for k in 0..p {
                let mut s = [V::ZERO; G];
                let mut rest = &packed[k * per..(k + 1) * per];
                for a0 in (0..dp).step_by(ROWS) {
                    let (block, tail) = rest.split_at((a0 + ROWS) * ROWS);
                    rest = tail;
                    let (full, diagonal) = block.split_at(a0 * ROWS);
                    let mut acc = [[V::ZERO; G]; ROWS];
                    for (ub, xrow) in full.chunks_exact(ROWS).zip(x.data.chunks_exact(np)) {
                        let xb: [V; G] = std::array::from_fn(|g| V::load(xrow, i0 + g * LANES));
                        for r in 0..ROWS {
                            let ubr = V::splat(ub[r]);
                            for g in 0..G {
                                acc[r][g] = ubr.mul_add(xb[g], acc[r][g]);
                            }
                        }
                    }
                    // The block's own columns: row r stops at the diagonal (U is zero above).
                    for db in 0..ROWS {
                        let xrow = &x.data[(a0 + db) * np..(a0 + db + 1) * np];
                        let xb: [V; G] = std::array::from_fn(|g| V::load(xrow, i0 + g * LANES));
                        for r in db..ROWS {
                            let ubr = V::splat(diagonal[db * ROWS + r]);
                            for g in 0..G {
                                acc[r][g] = ubr.mul_add(xb[g], acc[r][g]);
                            }
                        }
                    }
                    for r in 0..ROWS {
                        let cr = V::splat(c[k * dp + a0 + r]);
                        for g in 0..G {
                            let y = acc[r][g].sub(cr);
                            s[g] = y.mul_add(y, s[g]);
                        }
                    }
                }
                for g in 0..G {
                    V::splat(-0.5).mul_add(s[g], V::splat(bases[k])).store(out, k * np + i0 + g * LANES);
                }
            }
        }
    }
}

kernel! {
    /// The lower Cholesky factor L of the symmetric positive definite d × d row-major
    /// `a` into `l` (row-major, zero above the diagonal); false if `a` is not positive
    /// definite. Right-looking: after each pivot the trailing columns are updated by
    /// axpys, which vectorise, where the textbook form has one dependent dot product
    /// per entry.
    pub fn cholesky / cholesky_at(a: &[f64], d: usize, l: &mut [f64]) -> bool {
        assert!(a.len() == d * d && l.len() == d * d);
        // Row c of `work`, from entry c on, holds column c of the trailing matrix (by
        // symmetry, so it is contiguous).
        let mut work = a.to_vec();
        l.fill(0.0);
        for j in 0..d {
            let pivot = work[j * d + j];
            if !(pivot > 0.0 && pivot.is_finite()) {
                return false;
            }
            let ljj = pivot.sqrt();
            let (head, tail) = work.split_at_mut((j + 1) * d);
            let col = &mut head[j * d..];
            col[j] = ljj;
            for v in &mut col[j + 1..] {
                *v /= ljj;
            }
            for (c, trailing) in (j + 1..d).zip(tail.chunks_exact_mut(d)) {
                let f = -col[c];
                for (w, v) in trailing[c..].iter_mut().zip(&col[c..]) {
                    *w = f.mul_add(*v, *w);
                }
            }
            for i in j..d {
                l[i * d + j] = col[i];
            }
        }
        true
    }
}

kernel! {
    /// U = L⁻¹ for the lower-triangular d × d row-major `l`, into `u` (row-major, zero
    /// above the diagonal). Row by row, U_i = (e_i − Σ_{k<i} L_ik U_k) / L_ii, each
    /// term an axpy over the first k + 1 entries.
    pub fn invert_lower / invert_lower_at(l: &[f64], d: usize, u: &mut [f64]) {
        assert!(l.len() == d * d && u.len() == d * d);
        u.fill(0.0);
        for i in 0..d {
            let (done, rest) = u.split_at_mut(i * d);
            let ui = &mut rest[..d];
            ui[i] = 1.0;
            for k in 0..i {
                let f = -l[i * d + k];
                for (a, b) in ui[..=k].iter_mut().zip(&done[k * d..=k * d + k]) {
                    *a = f.mul_add(*b, *a);
                }
            }
            let lii = l[i * d + i];
            for v in &mut ui[..=i] {
                *v /= lii;
            }
        }
    }
}

kernel! {
    /// Turns weighted log-probabilities (`p` rows of `np`) into responsibilities in
    /// place — e_k = exp(lp_k − max), r_k = e_k / Σe — and writes each sample's
    /// log-sum-exp into `lse`.
    pub fn normalise / normalise_at(lp: &mut [f64], p: usize, np: usize, lse: &mut [f64]) {
        assert!(lp.len() == p * np && lse.len() == np && np.is_multiple_of(LANES));
        for i0 in (0..np).step_by(LANES) {
            let mut m = V::splat(f64::NEG_INFINITY);
            for k in 0..p {
                m = V::load(lp, k * np + i0).max(m);
            }
            let mut s = V::ZERO;
            for k in 0..p {
                let e = V::load(lp, k * np + i0).sub(m).exp_nonpositive();
                e.store(lp, k * np + i0);
                s = s.add(e);
            }
            for k in 0..p {
                V::load(lp, k * np + i0).div(s).store(lp, k * np + i0);
            }
            for l in 0..LANES {
                lse[i0 + l] = m.0[l] + s.0[l].ln();
            }
        }
    }
}

kernel! {
    /// For every component k (the rows of `resp`, P × np): N_k = Σ_i r_ki into `totals`
    /// (P) and Σ_i r_ki·x_bi into `sums` (P × dp). Four components share each pass
    /// over x, which then streams from L2 a quarter as often.
    pub fn weighted_sums / weighted_sums_at(x: &Columns, resp: &[f64], totals: &mut [f64], sums: &mut [f64]) {
        const K: usize = 4;
        let (dp, np, p) = (x.dp, x.np, totals.len());
        assert!(resp.len() == p * np && sums.len() == p * dp && np.is_multiple_of(LANES));
        for (k, total) in totals.iter_mut().enumerate() {
            let mut t = V::ZERO;
            for i0 in (0..np).step_by(LANES) {
                t = t.add(V::load(resp, k * np + i0));
            }
            *total = t.sum();
        }
        for k0 in (0..p).step_by(K) {
            // A short last group repeats the last component; its copies are not stored.
            let ks: [usize; K] = std::array::from_fn(|j| (k0 + j).min(p - 1));
            for b0 in (0..dp).step_by(ROWS) {
                let mut acc = [[V::ZERO; ROWS]; K];
                for i0 in (0..np).step_by(LANES) {
                    let xv: [V; ROWS] = std::array::from_fn(|q| V::load(&x.data, (b0 + q) * np + i0));
                    for j in 0..K {
                        let rv = V::load(resp, ks[j] * np + i0);
                        for q in 0..ROWS {
                            acc[j][q] = rv.mul_add(xv[q], acc[j][q]);
                        }
                    }
                }
                for j in 0..K.min(p - k0) {
                    for q in 0..ROWS {
                        sums[(k0 + j) * dp + b0 + q] = acc[j][q].sum();
                    }
                }
            }
        }
    }
}

kernel! {
    /// M-step scatter: the lower triangle (a ≥ b) of Σ_i r_i (x_i − μ)(x_i − μ)ᵀ over
    /// the given `samples` (indices into x) into `out` (dp × dp row-major), from
    /// W = √r ∘ (X − μ) built in `w`, scratch space kept by the caller so that repeated
    /// calls neither allocate nor fault pages in.
    pub fn weighted_scatter / weighted_scatter_at(x: &Columns, r: &[f64], samples: &[u32], mu: &[f64], out: &mut [f64], w: &mut Vec<f64>) {
        let (dp, np) = (x.dp, x.np);
        assert!(r.len() == np && mu.len() == dp && out.len() == dp * dp);
        let blocks = dp / ROWS;
        // W group-major (w[g][b][lane]): each lane group's dp vectors lie together, so
        // a block pair's inner loop reads two short contiguous runs per group. W is
        // built a chunk of samples at a time, small enough to stay in L1 while all the
        // block pairs pass over it; streaming all of it from L2 per pair costs more
        // than reloading the pairs' accumulators per chunk.
        const CHUNK_GROUPS: usize = 16;
        let groups = samples.len().div_ceil(LANES);
        w.resize(dp * CHUNK_GROUPS * LANES, 0.0);
        let mut acc = vec![[[V::ZERO; ROWS]; ROWS]; blocks * (blocks + 1) / 2];
        for g0 in (0..groups).step_by(CHUNK_GROUPS) {
            let len = CHUNK_GROUPS.min(groups - g0);
            for g in 0..len {
                // The last group's missing lanes get weight 0, so they add nothing.
                let mut idx = [0usize; LANES];
                let mut s = V::ZERO;
                for l in 0..LANES {
                    if let Some(&i) = samples.get((g0 + g) * LANES + l) {
                        idx[l] = i as usize;
                        s.0[l] = r[i as usize].sqrt();
                    }
                }
                for b in 0..dp {
                    let row = &x.data[b * np..(b + 1) * np];
                    let xb = V(std::array::from_fn(|l| row[idx[l]]));
                    s.mul(xb.sub(V::splat(mu[b]))).store(w, (g * dp + b) * LANES);
                }
            }
            let chunk = &w[..len * dp * LANES];
            let mut pair = 0;
            for ab in 0..blocks {
                for bb in 0..=ab {
                    let mut t = acc[pair];
                    for wg in chunk.chunks_exact(dp * LANES) {
                        let wa: [V; ROWS] = std::array::from_fn(|q| V::load(wg, (ab * ROWS + q) * LANES));
                        let wb: [V; ROWS] = std::array::from_fn(|q| V::load(wg, (bb * ROWS + q) * LANES));
                        for q1 in 0..ROWS {
                            for q2 in 0..ROWS {
                                t[q1][q2] = wa[q1].mul_add(wb[q2], t[q1][q2]);
                            }
                        }
                    }
                    acc[pair] = t;
                    pair += 1;
                }
            }
        }
        let mut pair = 0;
        for ab in 0..blocks {
            for bb in 0..=ab {
                for q1 in 0..ROWS {
                    for q2 in 0..ROWS {
                        let (a, b) = (ab * ROWS + q1, bb * ROWS + q2);
                        if b <= a {
                            out[a * dp + b] = acc[pair][q1][q2].sum();
                        }
                    }
                }
                pair += 1;
            }
        }
    }
}

/// Centres per pass of the distance kernels.
const GROUP: usize = 4;

/// Squared distances from the samples `i0..i0 + G·LANES` to the centres `idx`
/// (row-major, dp values each), each summed over the coordinates in order.
#[inline(always)]
fn sq_dists_block<const G: usize>(x: &Columns, centres: &[f64], idx: [usize; GROUP], i0: usize) -> [[V; G]; GROUP] {
    let (dp, np) = (x.dp, x.np);
    let mut acc = [[V::ZERO; G]; GROUP];
    for b in 0..x.d {
        let xb: [V; G] = std::array::from_fn(|g| V::load(&x.data, b * np + i0 + g * LANES));
        for q in 0..GROUP {
            let cb = V::splat(centres[idx[q] * dp + b]);
            for g in 0..G {
                let diff = xb[g].sub(cb);
                acc[q][g] = diff.mul_add(diff, acc[q][g]);
            }
        }
    }
    acc
}

kernel! {
    /// Squared distances from every (padded) sample to each of the `k` centres
    /// (row-major, dp values each, zero-padded), into `out` (k rows of np).
    pub fn sq_dists / sq_dists_at(x: &Columns, centres: &[f64], k: usize, out: &mut [f64]) {
        let np = x.np;
        assert!(k >= 1 && centres.len() == k * x.dp && out.len() == k * np && np.is_multiple_of(G * LANES));
        for i0 in (0..np).step_by(G * LANES) {
            for c0 in (0..k).step_by(GROUP) {
                // A short last group repeats the last centre; its copies are not stored.
                let idx: [usize; GROUP] = std::array::from_fn(|q| (c0 + q).min(k - 1));
                let acc = sq_dists_block::<G>(x, centres, idx, i0);
                for q in 0..GROUP.min(k - c0) {
                    for g in 0..G {
                        acc[q][g].store(out, (c0 + q) * np + i0 + g * LANES);
                    }
                }
            }
        }
    }
}

kernel! {
    /// For every (padded) sample, the index of the nearest of the `k` centres (row-major,
    /// dp values each, zero-padded) by squared distance, the first on ties, into
    /// `labels`, and that squared distance into `dist`.
    pub fn nearest / nearest_at(x: &Columns, centres: &[f64], k: usize, labels: &mut [usize], dist: &mut [f64]) {
        let np = x.np;
        assert!(k >= 1 && centres.len() == k * x.dp && labels.len() == np && dist.len() == np);
        assert!(np.is_multiple_of(G * LANES));
        for i0 in (0..np).step_by(G * LANES) {
            let mut best = [[f64::INFINITY; LANES]; G];
            let mut label = [[0usize; LANES]; G];
            for c0 in (0..k).step_by(GROUP) {
                // A short last group repeats the last centre, which can never win a strict `<`.
                let idx: [usize; GROUP] = std::array::from_fn(|q| (c0 + q).min(k - 1));
                let acc = sq_dists_block::<G>(x, centres, idx, i0);
                for q in 0..GROUP {
                    for g in 0..G {
                        for l in 0..LANES {
                            let v = acc[q][g].0[l];
                            if v < best[g][l] {
                                best[g][l] = v;
                                label[g][l] = idx[q];
                            }
                        }
                    }
                }
            }
            for g in 0..G {
                labels[i0 + g * LANES..][..LANES].copy_from_slice(&label[g]);
                dist[i0 + g * LANES..][..LANES].copy_from_slice(&best[g]);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use rand::RngExt;

    fn levels() -> Vec<Level> {
        let mut out = vec![Level::Baseline];
        #[cfg(target_arch = "x86_64")]
        {
            if is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma") {
                out.push(Level::Avx2);
            }
            if is_x86_feature_detected!("avx512f") && is_x86_feature_detected!("fma") {
                out.push(Level::Avx512);
            }
        }
        out
    }

    fn data(n: usize, d: usize, seed: u64) -> (Vec<f64>, Columns) {
        let mut rng = babble_seeds::stream!(seed, "kernels-test");
        let x: Vec<f64> = (0..n * d).map(|_| rng.random_range(0.0..0.4)).collect();
        let c = Columns::from_rows(&x, n, d);
        (x, c)
    }

    fn lower(dp: usize, d: usize, seed: u64) -> Vec<f64> {
        let mut rng = babble_seeds::stream!(seed, "kernels-test-u");
        let mut u = vec![0.0; dp * dp];
        for a in 0..d {
            for b in 0..=a {
                u[a * dp + b] = rng.random_range(-3.0..3.0);
            }
        }
        u
    }

    #[test]
    fn every_level_gives_the_same_bits() {
        for (n, d) in [(37, 5), (200, 24), (16, 1)] {
            let (_, x) = data(n, d, n as u64);
            let u = lower(x.dp, d, 1);
            let c: Vec<f64> = (0..x.dp).map(|a| if a < d { 0.1 * a as f64 } else { 0.0 }).collect();
            let spd: Vec<f64> = {
                let l = lower(d, d, 3);
                (0..d * d)
                    .map(|e| {
                        (0..d).map(|k| l[(e / d) * d + k] * l[(e % d) * d + k]).sum::<f64>()
                            + if e / d == e % d { 0.5 } else { 0.0 }
                    })
                    .collect()
            };
            let r: Vec<f64> = (0..x.np).map(|i| if i < n { (i % 7) as f64 / 7.0 } else { 0.0 }).collect();
            let centres: Vec<f64> =
                (0..3 * x.dp).map(|j| if j % x.dp < d { 0.05 * (j % 5) as f64 } else { 0.0 }).collect();
            let run = |level| {
                let mut dens = vec![0.0; 2 * x.np];
                let (us, mus) = ([u.clone(), lower(x.dp, d, 9)].concat(), [c.clone(), c.clone()].concat());
                weighted_log_densities_at(level, &x, &us, &mus, &[1.5, -0.5], &mut dens);
                let mut lp: Vec<f64> = (0..3 * x.np).map(|i| -((i * 7919 % 1000) as f64) / 10.0).collect();
                let mut lse = vec![0.0; x.np];
                normalise_at(level, &mut lp, 3, x.np, &mut lse);
                let (mut sums, mut totals) = (vec![0.0; 2 * x.dp], vec![0.0; 2]);
                let rr = [r.clone(), r.iter().rev().copied().collect()].concat();
                weighted_sums_at(level, &x, &rr, &mut totals, &mut sums);
                let total = totals[0] + totals[1];
                let mut scatter = vec![0.0; x.dp * x.dp];
                let all: Vec<u32> = (0..n as u32).collect();
                weighted_scatter_at(level, &x, &r, &all, &c, &mut scatter, &mut Vec::new());
                let (mut labels, mut dist) = (vec![0; x.np], vec![0.0; x.np]);
                nearest_at(level, &x, &centres, 3, &mut labels, &mut dist);
                let mut all = vec![0.0; 3 * x.np];
                sq_dists_at(level, &x, &centres, 3, &mut all);
                assert!((0..x.np).all(|i| all[labels[i] * x.np + i] == dist[i]));
                let (mut chol, mut inv) = (vec![0.0; d * d], vec![0.0; d * d]);
                assert!(cholesky_at(level, &spd, d, &mut chol));
                invert_lower_at(level, &chol, d, &mut inv);
                let bits = |v: &[f64]| v.iter().map(|f| f.to_bits()).collect::<Vec<_>>();
                let factors = [bits(&chol), bits(&inv)];
                (
                    bits(&dens),
                    bits(&lp),
                    bits(&lse),
                    bits(&sums),
                    total.to_bits(),
                    bits(&scatter),
                    labels,
                    bits(&dist),
                    factors,
                )
            };
            let want = run(Level::Baseline);
            for level in levels() {
                assert!(run(level) == want, "{level:?} differs from the baseline at n={n}, d={d}");
            }
        }
    }

    #[test]
    fn kernels_match_the_plain_formulas() {
        let (n, d) = (45, 6);
        let (x, cols) = data(n, d, 7);
        let dp = cols.dp;
        let u = lower(dp, d, 2);
        let mu: Vec<f64> = (0..dp).map(|a| if a < d { 0.2 + 0.01 * a as f64 } else { 0.0 }).collect();
        let mut dens = vec![0.0; cols.np];
        weighted_log_densities(&cols, &u, &mu, &[-2.0], &mut dens);
        let r: Vec<f64> = (0..cols.np).map(|i| if i < n { 0.5 + 0.01 * i as f64 } else { 0.0 }).collect();
        let (mut sums, mut totals) = (vec![0.0; dp], vec![0.0]);
        weighted_sums(&cols, &r, &mut totals, &mut sums);
        let total = totals[0];
        let mut scatter = vec![0.0; dp * dp];
        let all: Vec<u32> = (0..n as u32).collect();
        weighted_scatter(&cols, &r, &all, &mu, &mut scatter, &mut Vec::new());
        assert!((total - r.iter().sum::<f64>()).abs() < 1e-12);
        for i in 0..n {
            let xi = &x[i * d..(i + 1) * d];
            let q: f64 =
                (0..d).map(|a| (0..=a).map(|b| u[a * dp + b] * (xi[b] - mu[b])).sum::<f64>()).map(|y| y * y).sum();
            assert!((dens[i] - (-2.0 - 0.5 * q)).abs() < 1e-10 * (1.0 + q), "sample {i}");
        }
        for a in 0..d {
            let s: f64 = (0..n).map(|i| r[i] * x[i * d + a]).sum();
            assert!((sums[a] - s).abs() < 1e-12);
            for b in 0..=a {
                let s: f64 = (0..n).map(|i| r[i] * (x[i * d + a] - mu[a]) * (x[i * d + b] - mu[b])).sum();
                assert!((scatter[a * dp + b] - s).abs() < 1e-12, "({a},{b})");
            }
        }
        let centres: Vec<f64> = [&x[..d], &x[3 * d..4 * d], &x[9 * d..10 * d]]
            .iter()
            .flat_map(|c| c.iter().copied().chain(std::iter::repeat_n(0.0, dp - d)))
            .collect();
        let (mut labels, mut dist) = (vec![0; cols.np], vec![0.0; cols.np]);
        nearest(&cols, &centres, 3, &mut labels, &mut dist);
        for i in 0..n {
            let d2: Vec<f64> =
                (0..3).map(|k| (0..d).map(|b| (x[i * d + b] - centres[k * dp + b]).powi(2)).sum()).collect();
            let want = (0..3).min_by(|&a, &b| d2[a].total_cmp(&d2[b])).unwrap();
            assert_eq!(labels[i], want, "sample {i}");
            assert!((dist[i] - d2[want]).abs() < 1e-15);
        }
        assert_eq!((labels[0], labels[3], labels[9]), (0, 1, 2));
    }

    #[test]
    fn normalise_gives_responsibilities_and_log_sum_exp() {
        let np = 16;
        let mut lp: Vec<f64> = (0..2 * np).map(|i| -(i as f64) * 3.7).collect();
        let orig = lp.clone();
        let mut lse = vec![0.0; np];
        normalise(&mut lp, 2, np, &mut lse);
        for i in 0..np {
            let (a, b) = (orig[i], orig[np + i]);
            let m = a.max(b);
            let want = m + ((a - m).exp() + (b - m).exp()).ln();
            assert!((lse[i] - want).abs() < 1e-12);
            assert!((lp[i] + lp[np + i] - 1.0).abs() < 1e-15);
            assert!((lp[i] - (a - want).exp()).abs() < 1e-14);
        }
    }

    proptest! {
        #[test]
        fn exp_is_within_two_ulp(x in -708.0f64..=0.0) {
            let (got, want) = (exp_nonpositive(x), x.exp());
            let ulp = f64::from_bits(want.to_bits() + 1) - want;
            prop_assert!((got - want).abs() <= 2.0 * ulp, "exp({x}) = {got}, libm {want}");
        }

        #[test]
        fn exp_flushes_only_below_the_normal_range(x in -1.0e4f64..-708.0) {
            prop_assert_eq!(exp_nonpositive(x), 0.0);
        }
    }

    proptest! {
        #[test]
        fn cholesky_and_inverse_reconstruct(d in 1usize..30, seed in 0u64..1000, ridge in 1e-6f64..1.0) {
            let b = lower(d, d, seed);
            // A = B·Bᵀ + ridge·I is symmetric positive definite.
            let a: Vec<f64> = (0..d * d)
                .map(|e| {
                    let (i, j) = (e / d, e % d);
                    (0..d).map(|k| b[i * d + k] * b[j * d + k]).sum::<f64>() + if i == j { ridge } else { 0.0 }
                })
                .collect();
            let (mut l, mut u) = (vec![0.0; d * d], vec![0.0; d * d]);
            prop_assert!(cholesky(&a, d, &mut l));
            invert_lower(&l, d, &mut u);
            let scale = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            for i in 0..d {
                for j in 0..d {
                    let llt: f64 = (0..d).map(|k| l[i * d + k] * l[j * d + k]).sum();
                    prop_assert!((llt - a[i * d + j]).abs() <= 1e-12 * scale, "LLᵀ ≠ A at ({i},{j})");
                    let ul: f64 = (0..d).map(|k| u[i * d + k] * l[k * d + j]).sum();
                    let want = if i == j { 1.0 } else { 0.0 };
                    prop_assert!((ul - want).abs() <= 1e-9 * (1.0 + scale / ridge), "UL ≠ I at ({i},{j}): {ul}");
                    if j > i {
                        prop_assert!(l[i * d + j] == 0.0 && u[i * d + j] == 0.0);
                    }
                }
            }
        }
    }

    #[test]
    fn cholesky_refuses_what_is_not_positive_definite() {
        let mut l = vec![0.0; 4];
        assert!(!cholesky(&[1.0, 2.0, 2.0, 1.0], 2, &mut l));
        assert!(!cholesky(&[1.0, f64::NAN, f64::NAN, 1.0], 2, &mut l));
        assert!(!cholesky(&[0.0, 0.0, 0.0, 1.0], 2, &mut l));
    }

    #[test]
    fn exp_edges() {
        assert_eq!(exp_nonpositive(0.0), 1.0);
        assert_eq!(exp_nonpositive(f64::NEG_INFINITY), 0.0);
        assert!((exp_nonpositive(-1.0) - (-1.0f64).exp()).abs() < 1e-16);
    }
}
