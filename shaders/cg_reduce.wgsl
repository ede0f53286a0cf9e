// One workgroup folds the partials of a linear-solve reduction and updates the solver state.
// MODE 0: start (r.z, r.r); 1: alpha = r.z / p.q; 2: beta and the convergence test of CG;
// 3: convergence test of Jacobi. The solve is done when |r|^2 <= tol^2 |r0|^2 or the
// iteration cap is reached; later kernels of the solve then return at once.
#import params
#import fold
#import heat
#import solver

override MODE: u32 = 0u;

@group(0) @binding(1) var<storage, read> partials: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read_write> solver: Solver;

@compute @workgroup_size(RWG)
fn main(@builtin(local_invocation_id) lid: vec3<u32>) {
    if (MODE != 0u && solver.done != 0u) {
        return;
    }
    let s = fold(lid.x, partial_count(params.counts.x));
    if (lid.x != 0u) {
        return;
    }
    let tol2 = heat.solver.x;
    let cap = heat.options.x;
    if (MODE == 0u) {
        solver.rz = s.x;
        solver.rr = s.y;
        solver.rr0 = s.y;
        solver.iter = 0u;
        solver.alpha = 0.0;
        solver.beta = 0.0;
        solver.done = select(0u, 1u, s.y <= 0.0 || cap == 0u);
    } else if (MODE == 1u) {
        if (s.x <= 0.0) {
            solver.done = 1u;
        } else {
            solver.alpha = solver.rz / s.x;
        }
    } else if (MODE == 2u) {
        solver.beta = s.x / solver.rz;
        solver.rz = s.x;
        solver.rr = s.y;
        solver.iter = solver.iter + 1u;
        if (s.y <= tol2 * solver.rr0 || solver.iter >= cap) {
            solver.done = 1u;
        }
    } else {
        solver.rr = s.y;
        solver.iter = solver.iter + 1u;
        if (s.y <= tol2 * solver.rr0 || solver.iter >= cap) {
            solver.done = 1u;
        }
    }
}
