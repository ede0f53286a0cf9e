// Parameters every particle kernel shares. Importing this file binds `params` at group 0,
// binding 0.

// struct Params: declared in Rust (src/neighbours/params.rs), emitted by the composer.

@group(0) @binding(0) var<uniform> params: Params;
