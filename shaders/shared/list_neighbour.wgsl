// The neighbour that entry k of the chunk's part of the neighbour list names (neighbour.wgsl);
// the stage declares `nbr_list` as well.
#import cells
#import neighbour

fn list_neighbour(k: u32, pi: vec3<f32>) -> Neighbour {
    let e = nbr_list[k];
    return neighbour_image(entry_index(e), entry_shift(e), pi);
}
