//! `cargo bench -p gait-optimizer`: iterations and wall time per periodic library gait,
//! from the simple initial guess and warm-started from the neighbouring gait.

use gait_optimizer::generate::{bench, BenchRow};
use gait_optimizer::model::GaitModel;
use gait_optimizer::sqp::SqpSettings;

fn main() {
    let model = GaitModel::nominal();
    println!("{}", BenchRow::HEADER);
    for r in bench(&model, &SqpSettings::default()) {
        println!("{r}");
    }
}
