// Where heat_moments.wgsl and heat_geometry.wgsl recompute (SCOPE, modes from Rust:
// shared_constants::PrepareScope): everywhere; where the melt moves; or around the particles
// that boiled off in the last heat step (near_removed 1, heat_near_removed.wgsl; 2 beside
// them). Elsewhere a neighbourhood is unchanged since the last pass, and so are its tensors and
// conductances. The stage declares `info` and `near_removed`.
#import flags

override SCOPE: u32 = 0u;

// Whether particle i's free-surface correction may have changed.
fn may_have_changed(i: u32) -> bool {
    if (SCOPE == SCOPE_NEAR_MELT) {
        return moved_near(info[i]);
    }
    if (SCOPE == SCOPE_NEAR_REMOVED) {
        return near_removed[i] == 1.0;
    }
    return true;
}

// Whether any pair of particle i may have changed: i's correction or a neighbour's. Known only
// around evaporated particles (marked 0 there when none did); elsewhere true.
fn may_touch_changed(i: u32) -> bool {
    if (SCOPE == SCOPE_NEAR_REMOVED) {
        return near_removed[i] != 0.0;
    }
    return true;
}
