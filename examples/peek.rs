use rotmod::*;
fn main() {
    for (angle, periods) in [
        (AngleTreatment::FirstOrder, Periods::Whole),
        (AngleTreatment::Exact, Periods::Whole),
        (AngleTreatment::FirstOrder, Periods::Any),
    ] {
        let d = derive(Variant {
            model: Model::Paper,
            angle,
            periods,
        });
        println!("== {angle:?} {periods:?}");
        d.check_derivatives().unwrap();
        d.check_dimensions().unwrap();
        for (name, m) in [("dV", d.velocity_matrices()), ("dS", d.position_matrices())] {
            for i in 0..3 {
                for j in 0..3 {
                    println!(
                        "{name} M[{i}{j}] = {}",
                        m.multiplicative[(i, j)].collected()
                    );
                }
            }
            for i in 0..3 {
                println!("{name} b[{i}] = {}", m.bias[i].collected());
            }
        }
    }
    let s = static_errors();
    println!("{}", s.position_at_end()[0]);
}
