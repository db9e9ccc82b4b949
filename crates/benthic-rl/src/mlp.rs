//! Fully connected networks (the paper's actor and critic: hidden layers of 400 and 300 ReLU units,
//! Methods "Reinforcement learning framework") with hand-fused forward and backward passes.
//!
//! The networks are small and fixed, and a training run is about a million small matrix products,
//! so per-operation overhead decides the speed: every layer is one `faer` GEMM plus one fused loop
//! (bias and activation, or activation derivative), all buffers are allocated once in a
//! [`Workspace`], and the parameters of a network live in ONE flat vector so that Adam and the soft
//! target update are single loops. [`Mlp::backward_step`] runs those loops layer by layer, each
//! right after its layer's gradient, while the gradient is still in cache. The thin products (the 4
//! or 8 inputs of the first layer, the actor's 4 outputs) are hand loops instead, where faer's
//! per-call cost is most of their time; they sum exactly as faer does, so the numbers are faer's
//! either way. The gradients are checked against candle's autodiff and finite differences in the
//! tests.

use crate::real::Real;
use faer::linalg::matmul::matmul;
use faer::{Accum, MatMut, MatRef, Par};
use rand::Rng;
use serde::{Deserialize, Serialize};

/// The activation of the output layer (hidden layers are always ReLU).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Output {
    /// No activation (the critic's Q value).
    Identity,
    /// `tanh` (the actor: actions in `[-1, 1]`).
    Tanh,
}

/// The shape of a network: layer widths (input first, output last) and the output activation.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Shape {
    /// Widths `[n_in, hidden..., n_out]`.
    pub sizes: Vec<usize>,
    /// Output activation.
    pub output: Output,
}

impl Shape {
    /// Number of layers (weight matrices).
    pub fn layers(&self) -> usize {
        self.sizes.len() - 1
    }
    /// Input width.
    pub fn inputs(&self) -> usize {
        self.sizes[0]
    }
    /// Output width.
    pub fn outputs(&self) -> usize {
        *self.sizes.last().unwrap()
    }
    /// Offsets in the flat parameter vector: `(weights, biases)` of layer `l`. Weights are stored
    /// `[n_in x n_out]` row-major so a batch goes through as `X W + b`.
    pub fn offsets(&self, l: usize) -> (usize, usize) {
        let mut off = 0;
        for k in 0..l {
            off += self.sizes[k] * self.sizes[k + 1] + self.sizes[k + 1];
        }
        (off, off + self.sizes[l] * self.sizes[l + 1])
    }
    /// Total number of parameters.
    pub fn parameter_count(&self) -> usize {
        (0..self.layers())
            .map(|k| self.sizes[k] * self.sizes[k + 1] + self.sizes[k + 1])
            .sum()
    }
}

/// The most parameters a network read from a file may have (a 100000-wide layer is allowed by the
/// settings, but not several of them).
pub const MAX_PARAMETERS: usize = 100_000_000;

impl Shape {
    /// Checks a shape read from a file before anything is allocated for it: at least one layer,
    /// every width in `1..=100000`, the given input and output widths and output activation, and
    /// at most [`MAX_PARAMETERS`] parameters (computed without overflow). Returns the parameter
    /// count. `what` names the network in the message.
    pub fn check(
        &self,
        what: &str,
        inputs: usize,
        outputs: usize,
        output: Output,
    ) -> Result<usize, String> {
        let s = &self.sizes;
        if s.len() < 2 || s.len() > 1000 || s.iter().any(|&w| w == 0 || w > 100_000) {
            return Err(format!(
                "{what}: layer sizes {}: expected two to 1000 widths in 1..=100000",
                short_list(s)
            ));
        }
        if s[0] != inputs || s[s.len() - 1] != outputs {
            return Err(format!(
                "{what}: layer sizes {} do not fit the environment: expected {inputs} inputs and {outputs} outputs",
                short_list(s)
            ));
        }
        if self.output != output {
            return Err(format!(
                "{what}: output activation {:?}: expected {output:?}",
                self.output
            ));
        }
        let mut count = 0usize;
        for k in 0..s.len() - 1 {
            count = s[k]
                .checked_mul(s[k + 1])
                .and_then(|w| w.checked_add(s[k + 1]))
                .and_then(|l| l.checked_add(count))
                .filter(|&c| c <= MAX_PARAMETERS)
                .ok_or_else(|| {
                    format!(
                        "{what}: layer sizes {} give more than {MAX_PARAMETERS} parameters",
                        short_list(s)
                    )
                })?;
        }
        Ok(count)
    }
}

/// Layer sizes for a message (the first few).
fn short_list(s: &[usize]) -> String {
    if s.len() <= 12 {
        format!("{s:?}")
    } else {
        format!("{:?}... ({} layers)", &s[..12], s.len())
    }
}

/// A network: its shape and flat parameters `[W1, b1, W2, b2, ...]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Mlp<F> {
    /// The shape.
    pub shape: Shape,
    /// All parameters.
    pub params: Vec<F>,
}

impl<F: Real> Mlp<F> {
    /// Checks a network read from a file: its shape ([`Shape::check`]), one parameter per weight
    /// and bias, every parameter finite.
    pub fn check(
        &self,
        what: &str,
        inputs: usize,
        outputs: usize,
        output: Output,
    ) -> Result<(), String> {
        let n = self.shape.check(what, inputs, outputs, output)?;
        if self.params.len() != n {
            return Err(format!(
                "{what}: {} parameters where layer sizes {} need {n}",
                self.params.len(),
                short_list(&self.shape.sizes)
            ));
        }
        if let Some(i) = self.params.iter().position(|p| !p.to_f64().is_finite()) {
            return Err(format!("{what}: parameter {i} is not finite"));
        }
        Ok(())
    }
}

/// Buffers for one network at a maximum batch size (no allocation during training).
#[derive(Debug, Clone)]
pub struct Workspace<F> {
    batch: usize,
    /// Post-activations of every layer (`acts[l]` is the output of layer `l`), `[batch x width]`.
    acts: Vec<Vec<F>>,
    /// Gradient of the loss with respect to each layer's pre-activation.
    deltas: Vec<Vec<F>>,
    /// Gradient with respect to the input.
    pub d_input: Vec<F>,
    /// A hidden layer's product before its ReLU (forward) or before the ReLU derivative
    /// (backward), `[batch x widest hidden layer]`.
    ///
    /// Why a buffer of its own: applied in place (`*v = v.relu()`, `if h <= 0 { *d = 0 }`), the
    /// loop stores only where it changes a value, which LLVM compiles as a masked store
    /// (`vmaskmovps`), and a masked store costs AMD Zen tens of cycles: those two loops took 7 % of
    /// a training update on a Zen 3 core (BENCHMARKS.md). Read from here and written to the
    /// layer's buffer, the loop is a plain load, blend and store, with the same bits.
    pre: Vec<F>,
    /// The last layer's weights transposed, `[n_out x n_in]`, when that layer is thin (see
    /// [`ThinProduct`]); empty otherwise.
    last_transposed: Vec<F>,
}

impl<F: Real> Workspace<F> {
    /// Buffers for `shape` at batches of up to `batch` rows.
    pub fn new(shape: &Shape, batch: usize) -> Self {
        let acts = (1..shape.sizes.len())
            .map(|l| vec![F::ZERO; batch * shape.sizes[l]])
            .collect::<Vec<_>>();
        let widest_hidden = shape.sizes[1..shape.sizes.len() - 1]
            .iter()
            .copied()
            .max()
            .unwrap_or(0);
        Workspace {
            batch,
            deltas: acts.clone(),
            acts,
            d_input: vec![F::ZERO; batch * shape.inputs()],
            pre: vec![F::ZERO; batch * widest_hidden],
            last_transposed: if shape.outputs() <= THIN && shape.layers() > 1 {
                vec![F::ZERO; shape.outputs() * shape.sizes[shape.layers() - 1]]
            } else {
                Vec::new()
            },
        }
    }
    /// The network output of the last forward pass, `[rows x n_out]`.
    pub fn output(&self, rows: usize, n_out: usize) -> &[F] {
        &self.acts.last().unwrap()[..rows * n_out]
    }
}

/// Runs an elementwise loop compiled for the widest instruction set the CPU has (AVX-512 where
/// available, AVX2 otherwise, through `pulp`, the dispatcher faer uses).
///
/// Why: faer's GEMM kernels run AVX-512 code, and legacy SSE code (what the compiler emits for
/// the baseline x86-64 target) that runs after them pays a large penalty per instruction; measured
/// here, Adam over 124k parameters took 0.1 ms before the first GEMM and 0.7 ms after. VEX-encoded
/// code does not pay it, and is twice as wide besides. The arithmetic is the same IEEE operations
/// element by element (no fused multiply-add is introduced), so results are identical bit for bit
/// on every instruction set.
///
/// The closure must be small enough for LLVM to inline into the dispatcher's SIMD functions: one
/// that is not inlined compiles for the baseline target after all (Adam's loop did; it is now a
/// `pulp::WithSimd` operation, `AdamPass`). The release binary has no standalone closure of this
/// module (`nm -C target/release/examples/prof_update | grep 'mlp.*closure'` is empty).
#[inline(always)]
pub fn vectorized<R>(f: impl FnOnce() -> R) -> R {
    pulp::Arch::new().dispatch(f)
}

/// Largest depth (or, for a weight gradient, output height) that counts as thin: the first
/// layer (4 or 8 inputs) and the actor's last (4 outputs).
const THIN: usize = 8;

/// Whether a product `[rows x depth]` by `[depth x cols]` that overwrites its output goes through
/// [`ThinProduct`]: a batch (one row stays with faer, which sums a single row another way), a thin
/// depth and at least one full vector of columns.
fn thin(rows: usize, depth: usize, cols: usize) -> bool {
    rows >= 2 && depth <= THIN && cols >= 8
}

/// The same for a product added to its output (a layer's forward pass onto its biases): depth 1
/// stays with faer too, which then adds the single product to the output in one rounding.
fn thin_forward(rows: usize, depth: usize, cols: usize) -> bool {
    thin(rows, depth, cols) && depth >= 2
}

/// Whether a weight gradient `X^T D` (`X` is `[batch x n_in]`, `D` is `[batch x n_out]`) goes
/// through [`ThinProduct`]: a batch of at most [`THIN_GRADIENT_BATCH`], a thin input and at least
/// one full vector of outputs.
fn thin_gradient(batch: usize, n_in: usize, n_out: usize) -> bool {
    (2..=THIN_GRADIENT_BATCH).contains(&batch) && n_in <= THIN && n_out >= 8
}

/// The largest batch whose weight gradient [`ThinProduct`] sums as faer does: over a batch of 1024
/// faer splits the sum into blocks, so larger batches stay with it.
const THIN_GRADIENT_BATCH: usize = 256;

/// `out = X Y` (or `out += X Y` when `add`) for a product too thin for a GEMM's tiling: `out` is
/// `[rows x cols]` and `y` is `[depth x cols]`, both row-major; `X[r][p]` is
/// `x[r * strides.0 + p * strides.1]`.
///
/// Why by hand: faer's per-call cost dominates these products (64 x 4 by 4 x 400 took 10.9 us, 19
/// GFLOP/s, on a Zen 3 core; the sixteen thin products of a DDPG update took 115 us, 4 % of a
/// training step). Each output is the same sum as faer's: a chain of fused multiply-adds in depth
/// order from zero, then added to `out` once. The tests check this against faer bit for bit.
///
/// A `pulp` operation, so that the loops compile for the dispatcher's instruction set (in a
/// closure this size is not inlined into it, and its fused multiply-adds become calls to `fmaf`;
/// see [`AdamPass`]).
struct ThinProduct<'a, F> {
    out: &'a mut [F],
    rows: usize,
    cols: usize,
    depth: usize,
    x: &'a [F],
    strides: (usize, usize),
    y: &'a [F],
    add: bool,
}

impl<F: Real> ThinProduct<'_, F> {
    fn run(self) {
        pulp::Arch::new().dispatch(self)
    }
}

impl<F: Real> pulp::WithSimd for ThinProduct<'_, F> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) {
        let ThinProduct {
            out,
            rows,
            cols,
            depth,
            x,
            strides: (rs, ps),
            y,
            add,
        } = self;
        let out = &mut out[..rows * cols];
        let y = &y[..depth * cols];
        for (r, orow) in out.chunks_exact_mut(cols).enumerate() {
            let xr = |p: usize| x[r * rs + p * ps];
            // 64 columns are eight AVX2 (four AVX-512) registers of sums: enough independent
            // chains to keep both FMA units busy over a long depth (a weight gradient sums over
            // the whole batch).
            let mut s0 = 0;
            while s0 + 64 <= cols {
                thin_block::<F, 64>(&mut orow[s0..s0 + 64], s0, cols, depth, &xr, y, add);
                s0 += 64;
            }
            while s0 + 8 <= cols {
                thin_block::<F, 8>(&mut orow[s0..s0 + 8], s0, cols, depth, &xr, y, add);
                s0 += 8;
            }
            while s0 < cols {
                thin_block::<F, 1>(&mut orow[s0..s0 + 1], s0, cols, depth, &xr, y, add);
                s0 += 1;
            }
        }
    }
}

/// `B` columns of one row of [`ThinProduct`], their sums held in registers over the depth.
#[inline(always)]
fn thin_block<F: Real, const B: usize>(
    o: &mut [F],
    s0: usize,
    cols: usize,
    depth: usize,
    x: &impl Fn(usize) -> F,
    y: &[F],
    add: bool,
) {
    let mut acc = [F::ZERO; B];
    for p in 0..depth {
        let xv = x(p);
        let yrow = &y[p * cols + s0..][..B];
        for t in 0..B {
            acc[t] = xv.mul_add(yrow[t], acc[t]);
        }
    }
    let o = &mut o[..B];
    for t in 0..B {
        o[t] = if add { o[t] + acc[t] } else { acc[t] };
    }
}

fn mat<F: Real>(s: &[F], r: usize, c: usize) -> MatRef<'_, F> {
    MatRef::from_row_major_slice(&s[..r * c], r, c)
}
fn mat_mut<F: Real>(s: &mut [F], r: usize, c: usize) -> MatMut<'_, F> {
    MatMut::from_row_major_slice_mut(&mut s[..r * c], r, c)
}

impl<F: Real> Mlp<F> {
    /// A network initialised as in Lillicrap et al. (2015): hidden layers uniform in
    /// `+-1/sqrt(fan_in)`, the last layer uniform in `+-3e-3` so initial outputs are near zero.
    pub fn new(shape: Shape, rng: &mut impl Rng) -> Self {
        let mut params = vec![F::ZERO; shape.parameter_count()];
        for l in 0..shape.layers() {
            let (w, b) = shape.offsets(l);
            let fan_in = shape.sizes[l];
            let bound = if l + 1 == shape.layers() {
                3e-3
            } else {
                1.0 / (fan_in as f64).sqrt()
            };
            let n_out = shape.sizes[l + 1];
            for p in &mut params[w..b + n_out] {
                *p = F::from_f64(rng.random_range(-bound..bound));
            }
        }
        Mlp { shape, params }
    }

    /// Forward pass of `rows` inputs `x` (`[rows x n_in]` row-major) into `ws`; returns the
    /// outputs `[rows x n_out]`.
    pub fn forward<'w>(&self, x: &[F], rows: usize, ws: &'w mut Workspace<F>) -> &'w [F] {
        assert!(rows <= ws.batch, "batch larger than the workspace");
        let sh = &self.shape;
        let last = sh.layers() - 1;
        for l in 0..sh.layers() {
            let (n_in, n_out) = (sh.sizes[l], sh.sizes[l + 1]);
            let (wo, bo) = sh.offsets(l);
            let w = mat(&self.params[wo..bo], n_in, n_out);
            let bias = &self.params[bo..bo + n_out];
            let (prev, rest) = ws.acts.split_at_mut(l);
            let input: &[F] = if l == 0 { x } else { &prev[l - 1] };
            let out = &mut rest[0][..rows * n_out];
            // A hidden layer's product goes to `pre` and its ReLU into `out` (see `pre`).
            let product = if l < last {
                &mut ws.pre[..rows * n_out]
            } else {
                &mut *out
            };
            vectorized(|| {
                for row in product.chunks_exact_mut(n_out) {
                    row.copy_from_slice(bias);
                }
            });
            if thin_forward(rows, n_in, n_out) {
                let w = &self.params[wo..bo];
                ThinProduct {
                    out: product,
                    rows,
                    cols: n_out,
                    depth: n_in,
                    x: input,
                    strides: (n_in, 1),
                    y: w,
                    add: true,
                }
                .run();
            } else {
                matmul(
                    mat_mut(product, rows, n_out),
                    Accum::Add,
                    mat(input, rows, n_in),
                    w,
                    F::ONE,
                    Par::Seq,
                );
            }
            if l < last {
                let product = &ws.pre[..rows * n_out];
                vectorized(|| {
                    for (v, &p) in out.iter_mut().zip(product) {
                        *v = p.relu();
                    }
                });
            } else if sh.output == Output::Tanh {
                for v in out.iter_mut() {
                    *v = v.tanh();
                }
            }
        }
        ws.output(rows, sh.outputs())
    }

    /// Backward pass after [`Mlp::forward`] on the same `x` and `ws`: `d_out` is the gradient of
    /// the loss with respect to the outputs. Stores the parameter gradient in `grad` (when given,
    /// overwriting it, so no zeroing pass is needed;
    /// `None` skips the weight products, for gradients through the network only) and, when
    /// `want_input`, stores the input gradient in `ws.d_input`.
    pub fn backward(
        &self,
        x: &[F],
        rows: usize,
        ws: &mut Workspace<F>,
        d_out: &[F],
        mut grad: Option<&mut [F]>,
        want_input: bool,
    ) {
        self.output_delta(rows, ws, d_out);
        for l in (0..self.shape.layers()).rev() {
            self.layer_backward(l, x, rows, ws, grad.as_deref_mut(), want_input);
        }
    }

    /// [`Mlp::backward`] with a parameter gradient, then one Adam step on the parameters (and the
    /// soft update of `target` by `tau`, as [`Adam::step_tracked`]), taken layer by layer: each
    /// layer's step runs as soon as its gradient and the delta through its old weights are done,
    /// while that gradient and those weights are still in cache. The numbers are those of
    /// `backward` followed by `step_tracked`, bit for bit (tested); only the memory traffic differs.
    #[allow(clippy::too_many_arguments)]
    pub fn backward_step(
        &mut self,
        x: &[F],
        rows: usize,
        ws: &mut Workspace<F>,
        d_out: &[F],
        grad: &mut [F],
        opt: &mut Adam<F>,
        mut target: Option<(&mut Mlp<F>, F)>,
    ) {
        self.output_delta(rows, ws, d_out);
        let k = opt.begin_step();
        for l in (0..self.shape.layers()).rev() {
            self.layer_backward(l, x, rows, ws, Some(&mut *grad), false);
            let (wo, bo) = self.shape.offsets(l);
            let range = wo..bo + self.shape.sizes[l + 1];
            let target = target
                .as_mut()
                .map(|(t, tau)| (&mut t.params[range.clone()], *tau));
            opt.step_range(
                &k,
                wo,
                &mut self.params[range.clone()],
                &grad[range],
                target,
            );
        }
    }

    /// The last layer's delta from the gradient `d_out` with respect to the outputs.
    fn output_delta(&self, rows: usize, ws: &mut Workspace<F>, d_out: &[F]) {
        let sh = &self.shape;
        let last = sh.layers() - 1;
        let n_out = sh.outputs();
        let y = &ws.acts[last][..rows * n_out];
        let d = &mut ws.deltas[last][..rows * n_out];
        match sh.output {
            Output::Identity => d.copy_from_slice(&d_out[..rows * n_out]),
            Output::Tanh => {
                for ((d, &g), &y) in d.iter_mut().zip(d_out).zip(y) {
                    *d = g * (F::ONE - y * y);
                }
            }
        }
    }

    /// Layer `l`'s part of [`Mlp::backward`], after the layers above it: its parameter gradient
    /// into `grad` (when given) and its delta into the layer below (or `ws.d_input`).
    fn layer_backward(
        &self,
        l: usize,
        x: &[F],
        rows: usize,
        ws: &mut Workspace<F>,
        grad: Option<&mut [F]>,
        want_input: bool,
    ) {
        let sh = &self.shape;
        let last = sh.layers() - 1;
        let (n_in, n_out) = (sh.sizes[l], sh.sizes[l + 1]);
        let (wo, bo) = sh.offsets(l);
        if let Some(g) = grad {
            let input: &[F] = if l == 0 { x } else { &ws.acts[l - 1] };
            let delta = &ws.deltas[l];
            if thin_gradient(rows, n_in, n_out) {
                // X^T D with X thin: rows of the result are X's columns.
                ThinProduct {
                    out: &mut g[wo..bo],
                    rows: n_in,
                    cols: n_out,
                    depth: rows,
                    x: input,
                    strides: (1, n_in),
                    y: delta,
                    add: false,
                }
                .run();
            } else {
                matmul(
                    mat_mut(&mut g[wo..bo], n_in, n_out),
                    Accum::Replace,
                    mat(input, rows, n_in).transpose(),
                    mat(delta, rows, n_out),
                    F::ONE,
                    Par::Seq,
                );
            }
            let gb = &mut g[bo..bo + n_out];
            vectorized(|| {
                gb.fill(F::ZERO);
                for row in delta[..rows * n_out].chunks_exact(n_out) {
                    for (a, &d) in gb.iter_mut().zip(row) {
                        *a = *a + d;
                    }
                }
            });
        }
        if l == 0 && !want_input {
            return;
        }
        let w = mat(&self.params[wo..bo], n_in, n_out);
        let (lower, upper) = ws.deltas.split_at_mut(l);
        let delta = &upper[0];
        // Into a hidden layer the product goes to `pre`, and through the ReLU derivative
        // into the layer's delta (see `pre`).
        let target: &mut [F] = if l == 0 {
            &mut ws.d_input
        } else {
            &mut ws.pre[..rows * n_in]
        };
        if l == last && !ws.last_transposed.is_empty() && thin(rows, n_out, n_in) {
            // D W^T with W thin: through W transposed, so the columns are contiguous.
            let (wv, wt) = (
                &self.params[wo..bo],
                &mut ws.last_transposed[..n_in * n_out],
            );
            for (i, wrow) in wv.chunks_exact(n_out).enumerate() {
                for (j, &x) in wrow.iter().enumerate() {
                    wt[j * n_in + i] = x;
                }
            }
            ThinProduct {
                out: target,
                rows,
                cols: n_in,
                depth: n_out,
                x: delta,
                strides: (n_out, 1),
                y: wt,
                add: false,
            }
            .run();
        } else {
            matmul(
                mat_mut(target, rows, n_in),
                Accum::Replace,
                mat(delta, rows, n_out),
                w.transpose(),
                F::ONE,
                Par::Seq,
            );
        }
        if l > 0 {
            // ReLU derivative from the post-activation: 1 where it is positive.
            let h = &ws.acts[l - 1][..rows * n_in];
            let product = &ws.pre[..rows * n_in];
            let d = &mut lower[l - 1][..rows * n_in];
            vectorized(|| {
                for ((d, &p), &h) in d.iter_mut().zip(product).zip(h) {
                    *d = if h <= F::ZERO { F::ZERO } else { p };
                }
            });
        }
    }

    /// Soft target update `self <- tau * source + (1 - tau) * self` (Lillicrap et al. 2015).
    ///
    /// A target that has converged to within [`TINY`] of its source is set equal to it: left
    /// alone, the gap decays into subnormal numbers, which cost x86 about a hundred cycles each.
    pub fn soft_update(&mut self, source: &Mlp<F>, tau: F) {
        let tiny = F::from_f64(TINY);
        vectorized(|| {
            for (t, &s) in self.params.iter_mut().zip(&source.params) {
                *t = soft_step(*t, s, tau, tiny);
            }
        });
    }
}

/// Magnitude below which the optimiser's moments, gradients and target gaps are set to zero.
///
/// Why: on x86 every arithmetic operation with a subnormal operand or result (below about
/// 1.2e-38 in `f32`) takes a microcode assist of about a hundred cycles. In training a few per cent
/// of Adam's first moments decay into that range, and that alone made Adam ten times slower (the
/// profile in BENCHMARKS.md). The library forbids `unsafe`, so it cannot set the CPU's
/// flush-to-zero flags; it flushes explicitly instead. Flushing changes a parameter step by at most
/// `lr * TINY / eps`, i.e. nothing: Adam's step is `lr * m / (sqrt(v) + eps)` with `eps >= 1e-8`.
pub const TINY: f64 = 1e-30;

/// Square root of [`TINY`]: gradients below it are zeroed before they are squared into `v`.
const TINY_GRAD: f64 = 1e-15;

#[inline(always)]
fn flush<F: Real>(x: F, tiny: F) -> F {
    // Written as a select so the loop still vectorises.
    if x < tiny && x > F::ZERO - tiny {
        F::ZERO
    } else {
        x
    }
}

#[inline(always)]
fn soft_step<F: Real>(target: F, source: F, tau: F, tiny: F) -> F {
    let gap = source - target;
    if gap < tiny && gap > F::ZERO - tiny {
        source
    } else {
        target + tau * gap
    }
}

/// The per-step constants of one Adam step.
struct AdamCoefficients<F> {
    b1: F,
    b2: F,
    one_b1: F,
    one_b2: F,
    ic1: F,
    ic2: F,
    lr: F,
    eps: F,
    wd: F,
    tiny: F,
    tiny_grad: F,
}

/// One parameter's Adam step; returns the new parameter. A function, not a closure, so that it
/// can be forced inline and the loop around it vectorises.
#[inline(always)]
fn adam_element<F: Real>(k: &AdamCoefficients<F>, p: F, g: F, m: &mut F, v: &mut F) -> F {
    let gi = flush(g + k.wd * p, k.tiny_grad);
    *m = flush(k.b1 * *m + k.one_b1 * gi, k.tiny);
    *v = flush(k.b2 * *v + k.one_b2 * gi * gi, k.tiny);
    p - k.lr * (*m * k.ic1) / ((*v * k.ic2).sqrt() + k.eps)
}

/// Adam (Kingma and Ba 2015) with bias correction, as in PyTorch, over one flat parameter vector.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Adam<F> {
    /// Learning rate.
    pub lr: f64,
    /// First-moment decay.
    pub beta1: f64,
    /// Second-moment decay.
    pub beta2: f64,
    /// Denominator offset.
    pub eps: f64,
    /// L2 regularisation added to the gradient (MATLAB's `L2RegularizationFactor`).
    pub weight_decay: f64,
    /// Steps taken.
    pub t: u64,
    m: Vec<F>,
    v: Vec<F>,
}

impl<F: Real> Adam<F> {
    /// An optimiser for `n` parameters.
    pub fn new(n: usize, lr: f64, beta1: f64, beta2: f64, eps: f64, weight_decay: f64) -> Self {
        Adam {
            lr,
            beta1,
            beta2,
            eps,
            weight_decay,
            t: 0,
            m: vec![F::ZERO; n],
            v: vec![F::ZERO; n],
        }
    }

    /// Checks an optimiser read from a file for `n` parameters: finite settings, `n` finite
    /// moments each.
    pub fn check(&self, what: &str, n: usize) -> Result<(), String> {
        for (name, v) in [
            ("lr", self.lr),
            ("beta1", self.beta1),
            ("beta2", self.beta2),
            ("eps", self.eps),
            ("weight_decay", self.weight_decay),
        ] {
            if !v.is_finite() {
                return Err(format!("{what}: {name} = {v} is not finite"));
            }
        }
        if self.m.len() != n || self.v.len() != n {
            return Err(format!(
                "{what}: {} and {} moments for {n} parameters",
                self.m.len(),
                self.v.len()
            ));
        }
        if self
            .m
            .iter()
            .chain(&self.v)
            .any(|x| !x.to_f64().is_finite())
        {
            return Err(format!("{what}: a moment is not finite"));
        }
        Ok(())
    }

    /// One step: `p -= lr * m_hat / (sqrt(v_hat) + eps)`.
    pub fn step(&mut self, params: &mut [F], grad: &[F]) {
        self.step_tracked(params, grad, None);
    }

    /// One step, and then the soft update `target <- tau p + (1 - tau) target` of a target
    /// network in the same pass (DDPG's target networks; one pass over memory instead of two).
    pub fn step_tracked(&mut self, params: &mut [F], grad: &[F], target: Option<(&mut [F], F)>) {
        let k = self.begin_step();
        self.step_range(&k, 0, params, grad, target);
    }

    /// Advances the step count and returns the step's constants, for [`Adam::step_range`].
    fn begin_step(&mut self) -> AdamCoefficients<F> {
        self.t += 1;
        let t = self.t as i32;
        let (b1, b2) = (F::from_f64(self.beta1), F::from_f64(self.beta2));
        let (c1, c2) = (1.0 - self.beta1.powi(t), 1.0 - self.beta2.powi(t));
        AdamCoefficients {
            b1,
            b2,
            one_b1: F::ONE - b1,
            one_b2: F::ONE - b2,
            ic1: F::from_f64(1.0 / c1),
            ic2: F::from_f64(1.0 / c2),
            lr: F::from_f64(self.lr),
            eps: F::from_f64(self.eps),
            wd: F::from_f64(self.weight_decay),
            tiny: F::from_f64(TINY),
            tiny_grad: F::from_f64(TINY_GRAD),
        }
    }

    /// The step `k` on the parameters from `start` on (`params`, `grad` and `target` are that
    /// range of each vector). Each parameter's step depends on its own values only, so a step
    /// taken range by range equals one taken at once, bit for bit.
    fn step_range(
        &mut self,
        k: &AdamCoefficients<F>,
        start: usize,
        params: &mut [F],
        grad: &[F],
        target: Option<(&mut [F], F)>,
    ) {
        let range = start..start + params.len();
        pulp::Arch::new().dispatch(AdamPass {
            k,
            params,
            g: grad,
            m: &mut self.m[range.clone()],
            v: &mut self.v[range],
            target,
        })
    }
}

/// The loops of [`Adam::step_tracked`], as a `pulp` operation. A closure holding these loops is
/// too big for LLVM to inline into the dispatcher's SIMD functions, and then compiles for the
/// baseline target (SSE, 4 lanes, and SSE right after faer's AVX-512 code pays a transition
/// penalty; the profile in BENCHMARKS.md); `with_simd` is forced inline, so the loops get the
/// dispatcher's target features.
struct AdamPass<'a, F> {
    k: &'a AdamCoefficients<F>,
    params: &'a mut [F],
    g: &'a [F],
    m: &'a mut [F],
    v: &'a mut [F],
    target: Option<(&'a mut [F], F)>,
}

impl<F: Real> pulp::WithSimd for AdamPass<'_, F> {
    type Output = ();

    #[inline(always)]
    #[allow(clippy::needless_range_loop)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) {
        let AdamPass {
            k,
            params,
            g,
            m,
            v,
            target,
        } = self;
        // Indexed loop over equal-length slices: LLVM vectorises it (sqrt and division included).
        let n = params.len();
        let (g, m, v) = (&g[..n], &mut m[..n], &mut v[..n]);
        match target {
            None => {
                for i in 0..n {
                    params[i] = adam_element(k, params[i], g[i], &mut m[i], &mut v[i]);
                }
            }
            Some((target, tau)) => {
                let target = &mut target[..n];
                for i in 0..n {
                    params[i] = adam_element(k, params[i], g[i], &mut m[i], &mut v[i]);
                    target[i] = soft_step(target[i], params[i], tau, k.tiny);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn offsets_and_count() {
        let s = Shape {
            sizes: vec![4, 400, 300, 4],
            output: Output::Tanh,
        };
        assert_eq!(s.offsets(0), (0, 1600));
        assert_eq!(s.offsets(1), (2000, 2000 + 120_000));
        assert_eq!(
            s.parameter_count(),
            4 * 400 + 400 + 400 * 300 + 300 + 300 * 4 + 4
        );
    }

    #[test]
    fn adam_first_step_is_lr_times_sign() {
        // With bias correction the first step is -lr * g / (|g| + eps).
        let mut a = Adam::<f64>::new(2, 0.1, 0.9, 0.999, 0.0, 0.0);
        let mut p = vec![1.0, -2.0];
        a.step(&mut p, &[3.0, -0.5]);
        assert!((p[0] - 0.9).abs() < 1e-12 && (p[1] + 1.9).abs() < 1e-12);
        // Second step with the same gradient: m_hat = g, v_hat = g^2, so again lr * sign.
        a.step(&mut p, &[3.0, -0.5]);
        assert!((p[0] - 0.8).abs() < 1e-12 && (p[1] + 1.8).abs() < 1e-12);
    }

    #[test]
    fn adam_equals_the_textbook_formula_bit_for_bit() {
        // The dispatched (AVX2 or AVX-512) loop must give exactly the scalar IEEE result.
        let n = 1003;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let mut p: Vec<f32> = (0..n).map(|_| rng.random_range(-1.0..1.0)).collect();
        let mut q = p.clone();
        let (mut m, mut v) = (vec![0f32; n], vec![0f32; n]);
        let mut a = Adam::<f32>::new(n, 1e-3, 0.9, 0.999, 1e-8, 1e-4);
        for t in 1..=5 {
            let g: Vec<f32> = (0..n).map(|_| rng.random_range(-1.0..1.0)).collect();
            a.step(&mut p, &g);
            let (c1, c2) = (1.0 - 0.9f64.powi(t), 1.0 - 0.999f64.powi(t));
            let (ic1, ic2) = ((1.0 / c1) as f32, (1.0 / c2) as f32);
            for i in 0..n {
                let gi = g[i] + 1e-4f32 * q[i];
                m[i] = 0.9f32 * m[i] + (1.0 - 0.9f32) * gi;
                v[i] = 0.999f32 * v[i] + (1.0 - 0.999f32) * gi * gi;
                q[i] -= 1e-3f32 * (m[i] * ic1) / ((v[i] * ic2).sqrt() + 1e-8f32);
            }
        }
        assert_eq!(p, q);
    }

    #[test]
    fn tiny_moments_and_target_gaps_are_flushed_to_zero() {
        let mut a = Adam::<f32>::new(2, 1e-3, 0.9, 0.999, 1e-8, 0.0);
        let mut p = vec![0.5f32, 0.5];
        // A gradient below TINY_GRAD counts as zero; a normal one is kept.
        a.step(&mut p, &[1e-20, 1e-3]);
        assert_eq!(p[0], 0.5);
        assert!(p[1] < 0.5);
        // Moments decay 0.9 per step; without the flush they would become subnormal.
        for _ in 0..2000 {
            a.step(&mut p, &[0.0, 0.0]);
        }
        assert!(a.m.iter().chain(&a.v).all(|x| !x.is_subnormal()));
        assert_eq!(a.m[1], 0.0);
        // A target within TINY of its source snaps onto it; a farther one moves by tau.
        let shape = Shape {
            sizes: vec![1, 1],
            output: Output::Identity,
        };
        let src = Mlp::<f32> {
            shape: shape.clone(),
            params: vec![1.0, 2.0],
        };
        let mut tgt = Mlp::<f32> {
            shape,
            params: vec![1.0 + 1e-31, 0.0],
        };
        tgt.soft_update(&src, 0.5);
        assert_eq!(tgt.params, vec![1.0, 1.0]);
    }

    /// faer's product, `out (+)= A B`, with `A` and `B` given row-major.
    fn faer_product(
        out: &mut [f32],
        a: &[f32],
        b: &[f32],
        m: usize,
        k: usize,
        n: usize,
        add: bool,
    ) {
        let acc = if add { Accum::Add } else { Accum::Replace };
        matmul(
            mat_mut(out, m, n),
            acc,
            mat(a, m, k),
            mat(b, k, n),
            1.0,
            Par::Seq,
        );
    }

    #[test]
    fn thin_products_equal_faers_bit_for_bit() {
        // The three thin products of a pass, at the paper's widths and at others, against faer on
        // the same operands: the sums must be the same chains, not merely close.
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(17);
        let mut uniform =
            |n: usize| -> Vec<f32> { (0..n).map(|_| rng.random_range(-1.0..1.0)).collect() };
        let mut checked = 0;
        for rows in [2, 3, 17, 64, 100, 256] {
            for thin_width in [1, 2, 4, 5, 8] {
                for wide in [8, 9, 63, 64, 300, 400] {
                    assert!(thin(rows, thin_width, wide) && thin_gradient(rows, thin_width, wide));
                    assert_eq!(thin_forward(rows, thin_width, wide), thin_width >= 2);
                    // Forward through a first layer: out = bias + X W, X [rows x thin], W [thin x wide].
                    let (x, w, bias) = (
                        uniform(rows * thin_width),
                        uniform(thin_width * wide),
                        uniform(rows * wide),
                    );
                    let (mut ours, mut theirs) = (bias.clone(), bias.clone());
                    ThinProduct {
                        out: &mut ours,
                        rows,
                        cols: wide,
                        depth: thin_width,
                        x: &x,
                        strides: (thin_width, 1),
                        y: &w,
                        add: true,
                    }
                    .run();
                    faer_product(&mut theirs, &x, &w, rows, thin_width, wide, true);
                    // (At depth 1 they differ, and the forward pass keeps faer: below.)
                    assert!(
                        thin_width == 1 || bits(&ours) == bits(&theirs),
                        "forward {rows} x {thin_width} x {wide}"
                    );
                    // Weight gradient X^T D: X [rows x thin], D [rows x wide].
                    let d = uniform(rows * wide);
                    let xt: Vec<f32> = (0..thin_width * rows)
                        .map(|i| x[(i % rows) * thin_width + i / rows])
                        .collect();
                    let (mut ours, mut theirs) =
                        (vec![7.0; thin_width * wide], vec![7.0; thin_width * wide]);
                    ThinProduct {
                        out: &mut ours,
                        rows: thin_width,
                        cols: wide,
                        depth: rows,
                        x: &x,
                        strides: (1, thin_width),
                        y: &d,
                        add: false,
                    }
                    .run();
                    faer_product(&mut theirs, &xt, &d, thin_width, rows, wide, false);
                    assert_eq!(
                        bits(&ours),
                        bits(&theirs),
                        "gradient {thin_width} x {rows} x {wide}"
                    );
                    // Delta through a thin last layer: D W^T, D [rows x thin], W [wide x thin].
                    let (dl, wl) = (uniform(rows * thin_width), uniform(wide * thin_width));
                    let wt: Vec<f32> = (0..thin_width * wide)
                        .map(|i| wl[(i % wide) * thin_width + i / wide])
                        .collect();
                    let (mut ours, mut theirs) = (vec![7.0; rows * wide], vec![7.0; rows * wide]);
                    ThinProduct {
                        out: &mut ours,
                        rows,
                        cols: wide,
                        depth: thin_width,
                        x: &dl,
                        strides: (thin_width, 1),
                        y: &wt,
                        add: false,
                    }
                    .run();
                    faer_product(&mut theirs, &dl, &wt, rows, thin_width, wide, false);
                    assert_eq!(
                        bits(&ours),
                        bits(&theirs),
                        "delta {rows} x {thin_width} x {wide}"
                    );
                    checked += 3;
                }
            }
        }
        assert_eq!(checked, 6 * 5 * 6 * 3);
        // One row stays with faer (it sums a single row in another order), and so do products
        // that are not thin.
        assert!(!thin(1, 4, 400) && !thin(64, 9, 400) && !thin(64, 4, 7));
        assert!(!thin_gradient(1, 4, 400) && !thin_gradient(64, 9, 400));
        assert!(!thin_gradient(THIN_GRADIENT_BATCH + 1, 4, 400));
    }

    fn bits(v: &[f32]) -> Vec<u32> {
        v.iter().map(|x| x.to_bits()).collect()
    }

    #[test]
    fn backward_overwrites_the_gradient() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        let shape = Shape {
            sizes: vec![3, 6, 2],
            output: Output::Identity,
        };
        let net = Mlp::<f64>::new(shape.clone(), &mut rng);
        let x: Vec<f64> = (0..12).map(|_| rng.random_range(-1.0..1.0)).collect();
        let d: Vec<f64> = (0..8).map(|_| rng.random_range(-1.0..1.0)).collect();
        let mut ws = Workspace::new(&shape, 4);
        let mut clean = vec![0.0; net.params.len()];
        net.forward(&x, 4, &mut ws);
        net.backward(&x, 4, &mut ws, &d, Some(&mut clean), false);
        let mut dirty = vec![7.0; net.params.len()];
        net.backward(&x, 4, &mut ws, &d, Some(&mut dirty), false);
        assert_eq!(clean, dirty);
        assert!(clean.iter().any(|&g| g != 0.0));
    }

    #[test]
    fn backward_step_equals_backward_then_adam_bit_for_bit() {
        // The actor's shape (a thin first and last layer, as in training) and a critic's, over
        // several steps so that the moments matter; with weight decay and a target network.
        for (sizes, output) in [
            (vec![4, 40, 30, 4], Output::Tanh),
            (vec![8, 40, 30, 1], Output::Identity),
        ] {
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(21);
            let shape = Shape { sizes, output };
            let (n_in, n_out, rows) = (shape.inputs(), shape.outputs(), 16);
            let mut one = Mlp::<f32>::new(shape.clone(), &mut rng);
            let mut one_target = Mlp::<f32>::new(shape.clone(), &mut rng);
            let (mut two, mut two_target) = (one.clone(), one_target.clone());
            let n = one.params.len();
            let mut opt_one = Adam::<f32>::new(n, 1e-2, 0.9, 0.999, 1e-8, 1e-3);
            let mut opt_two = opt_one.clone();
            let mut ws = Workspace::new(&shape, rows);
            let (mut g_one, mut g_two) = (vec![0.0; n], vec![0.0; n]);
            for _ in 0..5 {
                let x: Vec<f32> = (0..rows * n_in)
                    .map(|_| rng.random_range(-1.0..1.0))
                    .collect();
                let d: Vec<f32> = (0..rows * n_out)
                    .map(|_| rng.random_range(-1.0..1.0))
                    .collect();
                one.forward(&x, rows, &mut ws);
                one.backward(&x, rows, &mut ws, &d, Some(&mut g_one), false);
                opt_one.step_tracked(&mut one.params, &g_one, Some((&mut one_target.params, 0.1)));
                two.forward(&x, rows, &mut ws);
                let target = Some((&mut two_target, 0.1));
                two.backward_step(&x, rows, &mut ws, &d, &mut g_two, &mut opt_two, target);
                assert_eq!(bits(&g_one), bits(&g_two));
                assert_eq!(bits(&one.params), bits(&two.params));
                assert_eq!(bits(&one_target.params), bits(&two_target.params));
                assert_eq!(opt_one, opt_two);
            }
            assert!(g_one.iter().all(|g| g.is_finite()) && g_one.iter().any(|&g| g != 0.0));
        }
    }

    #[test]
    fn forward_matches_naive_loops() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let shape = Shape {
            sizes: vec![3, 5, 4, 2],
            output: Output::Tanh,
        };
        let mut net = Mlp::<f64>::new(shape.clone(), &mut rng);
        for p in &mut net.params {
            *p = rng.random_range(-1.0..1.0);
        }
        let x: Vec<f64> = (0..6).map(|i| (i as f64 * 0.37).sin()).collect();
        let mut ws = Workspace::new(&shape, 2);
        let y = net.forward(&x, 2, &mut ws).to_vec();
        for r in 0..2 {
            let mut h: Vec<f64> = x[r * 3..r * 3 + 3].to_vec();
            for l in 0..3 {
                let (wo, bo) = shape.offsets(l);
                let (ni, no) = (shape.sizes[l], shape.sizes[l + 1]);
                let mut o = vec![0.0; no];
                for j in 0..no {
                    o[j] = net.params[bo + j];
                    for i in 0..ni {
                        o[j] += h[i] * net.params[wo + i * no + j];
                    }
                    o[j] = if l < 2 { o[j].max(0.0) } else { o[j].tanh() };
                }
                h = o;
            }
            for j in 0..2 {
                assert!((h[j] - y[r * 2 + j]).abs() < 1e-14);
            }
        }
    }
}
