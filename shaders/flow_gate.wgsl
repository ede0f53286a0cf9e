// Start of a flow step: a rebuild requested during the last step, or the clock at its target,
// halts the flow kernels of this submission until the host has acted.
#import flow

@compute @workgroup_size(1)
fn main() {
    if (atomicLoad(&flow_flags[FLAG_PENDING]) != 0u || atomicLoad(&flow_flags[FLAG_TARGET]) != 0u
        || atomicLoad(&flow_flags[FLAG_ERROR]) != 0u) {
        atomicStore(&flow_flags[FLAG_HALT], 1u);
    }
}
