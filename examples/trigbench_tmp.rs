fn main() {
    let n: usize = std::env::args().nth(1).unwrap().parse().unwrap();
    let std_: bool = std::env::args().nth(2).is_some();
    let mut acc = 0.0;
    for i in 0..n {
        let x = std::hint::black_box(0.3 + i as f64 * 1e-7);
        let (s, c) = if std_ { x.sin_cos() } else { microlauncher::dynamics::trig::sin_cos(x) };
        acc += s + c;
    }
    println!("{acc}");
}
