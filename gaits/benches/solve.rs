//! `cargo bench -p gaits`: iterations and wall time per periodic library gait,
//! from the simple initial guess and warm-started from the neighbouring gait.

use gaits::generate::{bench, BenchRow};
use gaits::model::GaitModel;
use gaits::sqp::SqpSettings;

fn main() {
    let model = GaitModel::nominal();
    println!("{}", BenchRow::HEADER);
    for r in bench(&model, &SqpSettings::default()) {
        println!("{r}");
    }
}
