// Reductions of vec4 partials: components x, y, z are summed, w takes the maximum. A
// per-particle kernel (workgroup size RWG) lets each thread fold RSPAN elements, combines its
// workgroup's values with workgroup_reduce and writes one partial; a single-workgroup kernel then
// folds all partials (partial_count of them).

var<workgroup> red: array<vec4<f32>, RWG>;

fn combine(a: vec4<f32>, b: vec4<f32>) -> vec4<f32> {
    return vec4<f32>(a.xyz + b.xyz, max(a.w, b.w));
}

// The workgroup's combined value, valid in invocation 0. Every invocation must call it.
fn workgroup_reduce(lid: u32, v: vec4<f32>) -> vec4<f32> {
    red[lid] = v;
    workgroupBarrier();
    for (var s = RWG / 2u; s > 0u; s = s >> 1u) {
        if (lid < s) {
            red[lid] = combine(red[lid], red[lid + s]);
        }
        workgroupBarrier();
    }
    return red[0];
}

// Identity of combine: sums start at 0, the maximum at -inf (f32 lowest).
const REDUCE_ZERO: vec4<f32> = vec4<f32>(0.0, 0.0, 0.0, -3.4e38);


// Element e (0 .. RSPAN) of thread lid in reduction workgroup g.
fn span_index(g: u32, e: u32, lid: u32) -> u32 {
    return (g * RSPAN + e) * RWG + lid;
}

// Partials written by a reduction over n elements.
fn partial_count(n: u32) -> u32 {
    return max((n + RWG * RSPAN - 1u) / (RWG * RSPAN), 1u);
}
