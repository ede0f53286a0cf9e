// State of one linear solve (conjugate gradients or Jacobi).
struct Solver {
    rz: f32,
    rr: f32,
    rr0: f32,
    alpha: f32,
    beta: f32,
    iter: u32,
    done: u32,
    _pad: u32,
}
