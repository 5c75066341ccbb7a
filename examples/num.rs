fn main() {
    let cases = rotmod::numeric::cases();
    for periods in [1.0, 10.0, 1e3, 1e3 + 0.37, 1e4] {
        let t = std::time::Instant::now();
        let all = rotmod::numeric::compare(&cases, periods);
        let w = rotmod::numeric::worst(&all).unwrap();
        println!(
            "{periods}: {} entries, worst {:.3e} ({} {:?} {:?} {} {}) in {:?}",
            all.len(),
            w.discrepancy,
            w.case,
            w.model,
            w.angle,
            w.quantity,
            w.axis,
            t.elapsed()
        );
    }
}
