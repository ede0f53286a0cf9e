fn main() {
    let gpu = ebweld::gpu::Gpu::open(None).unwrap();
    println!("{}", gpu.describe());
}
