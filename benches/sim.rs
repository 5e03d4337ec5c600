//! Criterion benches for the simulator (issue "See the motion"): the memo's
//! demonstration trajectory simulated over 20 s on the Figure 7 plant.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use jm::sim::{Plant, Response};

fn simulate(c: &mut Criterion) {
    let traj = jm::demo::generator().fastest().unwrap();
    let plant = Plant::from_memo(1.0, 0.05).unwrap();
    for hz in [100.0, 1000.0] {
        c.bench_function(&format!("simulate_demo_20s/trace_{hz}hz"), |b| {
            b.iter(|| {
                let r = Response::of(black_box(&traj), 0, plant).unwrap();
                r.trace(0.0, 20.0, hz).unwrap()
            })
        });
    }
}

criterion_group!(benches, simulate);
criterion_main!(benches);
