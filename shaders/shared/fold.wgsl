// Folding all partials in one workgroup. The stage declares `partials`.
#import reduce

// Folds partials[0 .. count] in one workgroup; the result is valid in invocation 0.
fn fold(lid: u32, count: u32) -> vec4<f32> {
    var v = REDUCE_ZERO;
    for (var k = lid; k < count; k = k + RWG) {
        v = combine(v, partials[k]);
    }
    return workgroup_reduce(lid, v);
}
