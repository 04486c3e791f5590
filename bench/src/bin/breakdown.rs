//! Where one LM iteration's time goes on a g2o file: linearize, factorize,
//! solve, cost. `cargo run --release -p springs-bench --bin breakdown -- FILE`

use springs_bench::median_ms;
use springs_scenes::g2o;
use springs_solver::optimizer::Workspace;
use springs_solver::Ordering;

fn main() {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "../shared/datasets/M3500.g2o".into());
    let file = g2o::read_file(&path).expect("readable file");
    let c = g2o::to_factor_graph(&file).expect("convertible file");
    for o in [Ordering::Amd, Ordering::MinimumDegree] {
        let t_ws = median_ms(3, || {
            Workspace::new(&c.graph, &c.values, &o).expect("workspace");
        });
        let mut ws = Workspace::new(&c.graph, &c.values, &o).expect("workspace");
        let t_lin = median_ms(9, || ws.linearize(&c.graph, &c.values).expect("linearize"));
        let t_fac = median_ms(9, || ws.factorize().expect("factorize"));
        let t_cost = median_ms(9, || {
            std::hint::black_box(c.graph.cost(&c.values));
        });
        println!(
            "{path} {}: workspace {t_ws:.2} ms, linearize {t_lin:.2} ms, factorize {t_fac:.2} ms, cost {t_cost:.2} ms, nnz(L) {}, supernodal {}",
            o.name(),
            ws.cholesky().nnz_l(),
            ws.cholesky().is_supernodal()
        );
    }
}
