use considerate_vision::cv::read_image;
use considerate_vision::detector::Thresholds;
use considerate_vision::models;
use considerate_vision::runtime::{Networks, Options};
fn main() {
    let mut n = Networks::load(&models::default_dir(), &Options::default()).unwrap();
    let img = read_image(std::path::Path::new("/usr/share/darknet/data/person.jpg")).unwrap();
    for d in n.detect(&img, &Thresholds::default()).unwrap() { println!("{} {:.3} {:?}", d.class, d.confidence, d.bbox); }
}
