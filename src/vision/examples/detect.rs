//! Print the detector's boxes for images: `cargo run --release -p considerate_vision --example detect -- IMAGE...`
use considerate_vision::{
    cv::read_image,
    detector::Thresholds,
    models,
    runtime::{Networks, Options, PeopleModel},
};
fn main() {
    // YOLO is loaded for the people model before MultiPose
    let o = Options { people: PeopleModel::YoloMoveNet, ..Options::default() };
    let mut n = Networks::load(&models::default_dir(), &o).unwrap_or_else(|e| panic!("{e}"));
    for p in std::env::args().skip(1) {
        let img = read_image(std::path::Path::new(&p)).unwrap_or_else(|e| panic!("{e}"));
        println!("{p} ({}x{})", img.width, img.height);
        for d in n.detect(&img, &Thresholds { confidence: 0.1, ..Thresholds::default() }).unwrap() {
            println!(
                "  {:>12} {:.3} [{:.0} {:.0} {:.0} {:.0}]",
                d.class, d.confidence, d.bbox.xmin, d.bbox.ymin, d.bbox.xmax, d.bbox.ymax
            );
        }
    }
}
