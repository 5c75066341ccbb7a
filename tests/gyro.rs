//! The gyro channel of the numeric proof (issue 18): the quadrature of
//! ψ, ΔV, ΔS against closed forms derived by hand (each derivation in the
//! test's comment; docs/gyro-notes.md has them at length).
//!
//! Conventions: C = R_y(ωt) = [[c,0,s],[0,1,0],[−s,0,c]] (12), so
//! Cᵀ = [[c,0,−s],[0,1,0],[s,0,c]] and ω_rel = (0, −ω, 0); ψ̇ = CᵀΔω_O,
//! ΔV̇ = (accelerometers) + ψ × A_P, ΔṠ = ΔV; e_y × A_P = (a_z, 0, −a_x).
//!
//! Tolerances: the quadrature runs in double-double; its rule's error is
//! below 1e-30 relative, and the sums of a few hundred periods lose a few
//! digits to the cancellation of whole periods, so 1e-24 relative to the
//! size of the terms (1e-8 of f64's 1e-16 left as margin, well above
//! rounding and far below any wrong term, which would be of relative
//! size 1).

use rotmod::Platform;
use rotmod::model::frames::{AngleTreatment, Model};
use rotmod::model::schedule::Schedule;
use rotmod::model::schedule::schemes::shipped_scheme;
use rotmod::model::sources::Source;
use rotmod::numeric::proof::gyro_quadrature::{
    AttitudeErrors, integrate_gyro, integrate_gyro_schedule,
};
use rotmod::numeric::proof::gyro_rate::{GyroErrors, GyroMount};
use rotmod::numeric::proof::parameters::Parameters;
use rotmod::numeric::real::dd::DoubleDouble as D;
use rotmod::numeric::real::scalar::Real as _;

const A: [f64; 3] = [0.05, 9.81, -0.03];

fn acceleration() -> [D; 3] {
    A.map(D::from)
}

fn zero3() -> [[D; 3]; 3] {
    [[D::from(0.0); 3]; 3]
}
const TIGHT: f64 = 1e-24;

fn d(x: f64) -> D {
    D::from(x)
}

fn accelerometers(rate: f64) -> Parameters<D> {
    let mut p = Parameters::<D>::zero(rate);
    p.acceleration = A.map(d);
    p
}

fn schedule(name: &str) -> Schedule {
    match shipped_scheme(name).expect("a shipped scheme").platform {
        Platform::Schedule(s) => s,
        Platform::Continuous(_) => panic!("{name} is continuous"),
    }
}

fn cross64(u: [f64; 3], v: [f64; 3]) -> [f64; 3] {
    cross(u.map(d), v.map(d)).map(|x| x.to_f64())
}

fn cross(u: [D; 3], v: [D; 3]) -> [D; 3] {
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

/// Each of ψ, ΔV, ΔS equal to `expected` within TIGHT of `size`.
fn assert_close(got: &AttitudeErrors<D>, expected: [[D; 3]; 3], size: [f64; 3], what: &str) {
    let got = [got.attitude, got.velocity, got.position];
    for (q, name) in ["psi", "dV", "dS"].iter().enumerate() {
        for i in 0..3 {
            let error = (got[q][i] - expected[q][i]).abs().to_f64();
            assert!(
                error <= TIGHT * size[q],
                "{what}: {name}[{i}] = {:e}, expected {:e}",
                got[q][i].to_f64(),
                expected[q][i].to_f64()
            );
        }
    }
}

fn block(p: &Parameters<D>, g: &GyroErrors<D>, t: f64) -> AttitudeErrors<D> {
    integrate_gyro(
        p,
        g,
        GyroMount::Block,
        Model::Complete,
        AngleTreatment::Exact,
        d(t),
    )
    .unwrap()
}

#[test]
fn a_static_bias_tilts_linearly() {
    // C = I: ψ̇ = G0, so ψ = G0·T, ∫₀ᵀψ = G0·T²/2, ∫₀ᵀ∫ψ = G0·T³/6, and
    // ΔV = (G0 T²/2) × A_P, ΔS = (G0 T³/6) × A_P. The same for either mount.
    let g0 = [1e-6, -2e-6, 3e-6];
    let mut g = GyroErrors::<D>::zero();
    g.set_axes(Source::GyroBias, g0.map(d));
    let t = 1234.5;
    let td = d(t);
    let expected = [
        g0.map(|x| d(x) * td),
        cross(g0.map(|x| d(x) * td * td / d(2.0)), acceleration()),
        cross(g0.map(|x| d(x) * td * td * td / d(6.0)), acceleration()),
    ];
    let size = [4e-3, 30.0, 1e4];
    assert_close(&block(&accelerometers(0.0), &g, t), expected, size, "block");
    let platform = integrate_gyro(
        &accelerometers(0.63),
        &g,
        GyroMount::Platform,
        Model::Complete,
        AngleTreatment::Exact,
        d(t),
    )
    .unwrap();
    assert_close(&platform, expected, size, "platform");
}

#[test]
fn a_horizontal_bias_under_continuous_rotation_averages_to_a_tilt() {
    // ψ̇ = Cᵀ(g_x, 0, g_z) = (c g_x − s g_z, 0, s g_x + c g_z), θ = ωt, so
    // ψ_x = (g_x s − g_z(1 − c))/ω, ψ_z = (g_x(1 − c) + g_z s)/ω: ψ(NP) = 0.
    // ∫₀ᵀ s = ∫₀ᵀ c = 0, ∫₀ᵀ(T − t)s = T/ω, ∫₀ᵀ(T − t)c = 0 over whole
    // periods, so ∫ψ = (T/ω)(−g_z, 0, g_x) and
    // ∫(T − t)ψ = ((g_x T/ω − g_z T²/2)/ω, 0, (g_x T²/2 + g_z T/ω)/ω).
    let (gx, gz, w) = (2e-6, -1e-6, 0.63);
    let mut g = GyroErrors::<D>::zero();
    g.set_axes(Source::GyroBias, [d(gx), d(0.0), d(gz)]);
    let periods = 361.0;
    let t = periods * std::f64::consts::TAU / w;
    // T in f64 is off from 361 periods by a rounding, ~4e-13 s: ψ then
    // moves by |G0|·4e-13 ~ 1e-18, so the run length is taken in
    // double-double from 2π itself.
    let t_dd = d(periods) * D::tau() / d(w);
    let p = accelerometers(w);
    let e = integrate_gyro(
        &p,
        &g,
        GyroMount::Block,
        Model::Complete,
        AngleTreatment::Exact,
        t_dd,
    )
    .unwrap();
    let expected = [
        [0.0; 3],
        cross64([-gz * t / w, 0.0, gx * t / w], A),
        cross64(
            [
                (gx * t / w - gz * t * t / 2.0) / w,
                0.0,
                (gx * t * t / 2.0 + gz * t / w) / w,
            ],
            A,
        ),
    ];
    // The expected values are f64, a few roundings each (T, T/ω, T²):
    // 1e-14 of their size.
    let size = [1e-10, 1e-1, 1e3];
    for (q, (got, want)) in [e.attitude, e.velocity, e.position]
        .iter()
        .zip(expected)
        .enumerate()
    {
        for i in 0..3 {
            let error = (got[i].to_f64() - want[i]).abs();
            assert!(
                error <= 1e-14 * size[q],
                "{q} {i}: {:e} vs {:e}",
                got[i].to_f64(),
                want[i]
            );
        }
    }
}

#[test]
fn the_rotation_axis_scale_error_grows_with_the_angle_turned() {
    // ω_rel = (0, −ω, 0): Δω_O = (0, −G1y ω, 0), and Cᵀ leaves y alone, so
    // ψ = (0, −G1y ω t, 0) for any t (not only whole periods):
    // ΔV = (0, −G1y ω T²/2, 0) × A_P, ΔS = (0, −G1y ω T³/6, 0) × A_P.
    let (g1y, w, t) = (1e-4, 0.63, 1000.3);
    let mut g = GyroErrors::<D>::zero();
    g.set_axis(Source::GyroScale, 1, d(g1y));
    let (o, rate) = (d(0.0), -d(g1y) * d(w));
    let td = d(t);
    let expected = [
        [o, rate * td, o],
        cross([o, rate * td * td / d(2.0), o], acceleration()),
        cross([o, rate * td * td * td / d(6.0), o], acceleration()),
    ];
    assert_close(
        &block(&accelerometers(w), &g, t),
        expected,
        [1e-1, 1e3, 1e6],
        "G1y",
    );
    // The other scale errors see no rate: G1x, G1z leave nothing.
    let mut other = GyroErrors::<D>::zero();
    other.set_axes(Source::GyroScale, [d(1e-4), d(0.0), d(1e-4)]);
    assert_close(
        &block(&accelerometers(w), &other, t),
        zero3(),
        [1.0; 3],
        "G1x,z",
    );
}

#[test]
fn a_non_orthogonality_is_seen_through_the_table_rate() {
    // Δω_O = G2·(0, −ω, 0) = −ω(γ_xy, 0, γ_zy): a horizontal bias in the
    // block with g_x = −ωγ_xy, g_z = −ωγ_zy. By the horizontal-bias case,
    // over whole periods ψ = 0 and ΔV = (T/ω)(−g_z, 0, g_x) × A_P
    // = T(γ_zy, 0, −γ_xy) × A_P, whatever ω: the mean tilt is the
    // misalignment itself. γ_yx, γ_yz, γ_xz, γ_zx multiply ω_x or ω_z = 0.
    let (xy, zy, w) = (5e-5, -3e-5, 0.63);
    let periods = 200.0;
    let t_dd = d(periods) * D::tau() / d(w);
    let t = t_dd.to_f64();
    let mut g = GyroErrors::<D>::zero();
    g.set(Source::GyroNonOrthogonality, 0, 1, d(xy));
    g.set(Source::GyroNonOrthogonality, 2, 1, d(zy));
    let p = accelerometers(w);
    let e = integrate_gyro(
        &p,
        &g,
        GyroMount::Block,
        Model::Complete,
        AngleTreatment::Exact,
        t_dd,
    )
    .unwrap();
    let dv = cross64([zy * t, 0.0, -xy * t], A);
    for i in 0..3 {
        assert!(e.attitude[i].abs().to_f64() < 1e-24, "{:?}", e.attitude);
        // f64 expected values (|ΔV| ~ 1 m/s), a few roundings: 1e-14.
        assert!(
            (e.velocity[i].to_f64() - dv[i]).abs() < 1e-14,
            "{:?} {dv:?}",
            e.velocity
        );
    }
    let mut unseen = GyroErrors::<D>::zero();
    for (i, j) in [(1, 0), (1, 2), (0, 2), (2, 0)] {
        unseen.set(Source::GyroNonOrthogonality, i, j, d(1e-4));
    }
    assert_close(&block(&p, &unseen, 777.0), zero3(), [1.0; 3], "unseen");
}

/// The errors at `t` s of the shipped scheme `scheme` under a rotation
/// axis (y) gyro scale error `g1y` alone, the block mount, the complete
/// model: the case the schemes cancel or leave.
fn rotation_axis_scale(scheme: &str, g1y: f64, p: &Parameters<D>, t: f64) -> AttitudeErrors<D> {
    let mut g = GyroErrors::<D>::zero();
    g.set_axis(Source::GyroScale, 1, d(g1y));
    integrate_gyro_schedule(
        p,
        &g,
        &schedule(scheme),
        GyroMount::Block,
        Model::Complete,
        AngleTreatment::Exact,
        d(t),
    )
    .unwrap()
}

#[test]
fn reversing_returns_the_rotation_axis_scale_error_but_leaves_its_mean_tilt() {
    // reversing.toml: +360° then −360° about y, 10 s each. ψ_y = −G1y·θ(t),
    // θ the table angle: a triangle 0 → 2π → 0, so ψ(T_c) = 0 but
    // ∫₀^{T_c} θ = 20π and, θ symmetric about t = 10, ∫(T_c − t)θ =
    // 10·20π = 200π. Per cycle ΔV_c = −20π·G1y·e_y × A_P and
    // ΔS_c = −200π·G1y·e_y × A_P; over N cycles (ΔV grows by ΔV_c per
    // cycle) ΔV = N·ΔV_c and ΔS = N·ΔS_c + T_c·N(N − 1)/2·ΔV_c.
    let g1y = 1e-4;
    let n = 3.0;
    let e = rotation_axis_scale("reversing", g1y, &accelerometers(0.0), n * 20.0);
    let pi = std::f64::consts::PI;
    let dv_cycle = -20.0 * pi * g1y;
    let ds_cycle = -200.0 * pi * g1y;
    let expected = [
        [0.0; 3],
        cross64([0.0, n * dv_cycle, 0.0], A),
        cross64(
            [
                0.0,
                n * ds_cycle + 20.0 * n * (n - 1.0) / 2.0 * dv_cycle,
                0.0,
            ],
            A,
        ),
    ];
    // Expected values in f64, a few roundings: 1e-14 of their size (ΔS
    // ~ 6 m, so 1e-14 · 10).
    let got = [e.attitude, e.velocity, e.position];
    for q in 0..3 {
        for i in 0..3 {
            let error = (got[q][i].to_f64() - expected[q][i]).abs();
            assert!(error < 1e-13, "{q} {i}: {got:?} {expected:?}");
        }
    }
    assert!(e.velocity[2].to_f64().abs() > 5e-4, "the residual is there");
    // e_y × A_P = (a_z, 0, −a_x): with A_P vertical the tilt about y moves
    // no velocity, the one condition under which reversing cancels G1y in
    // ΔV and ΔS too.
    let mut vertical = accelerometers(0.0);
    vertical.acceleration = [d(0.0), d(9.81), d(0.0)];
    let e = rotation_axis_scale("reversing", g1y, &vertical, n * 20.0);
    assert_close(&e, zero3(), [1.0; 3], "vertical A_P");
}

#[test]
fn the_four_stage_scheme_cancels_the_rotation_axis_scale_error_in_velocity() {
    // four-stage-180.toml: stages of 30 s dwell, 30 s turn, 30 s dwell with
    // turns +180°, −180°, −180°, +180°: θ(t) is 0,↗π,π | π,↘0,0 | 0,↘−π,−π |
    // −π,↗0,0. ∫θ per stage: +45π, +45π, −45π, −45π, so ∫₀^{T_c}θ = 0 and
    // ψ(T_c) = 0, ΔV(T_c) = 0. ∫tθ per stage (hand, see the notes):
    // 3000π, 5100π, −11100π, −13200π, total −16200π, so
    // ∫(T_c − t)ψ_y = −G1y(T_c·0 + 16200π) and ΔS_c = −16200π·G1y·e_y × A_P,
    // growing by ΔS_c per cycle (ΔV_c = 0): a residual ∝ T in position.
    let g1y = 1e-4;
    let n = 2.0;
    let e = rotation_axis_scale("four-stage-180", g1y, &accelerometers(0.0), n * 360.0);
    let ds = -d(16200.0) * D::pi() * d(g1y) * d(n);
    let o = d(0.0);
    let expected = [[o; 3], [o; 3], cross([o, ds, o], acceleration())];
    assert_close(&e, expected, [1e-3, 1e1, 1e2], "four-stage");
}

#[test]
fn the_block_mount_refuses_an_angle_error() {
    let mut p = accelerometers(0.63);
    p.angle_error = d(1e-3);
    let g = GyroErrors::<D>::zero();
    let run = |mount| {
        integrate_gyro(
            &p,
            &g,
            mount,
            Model::Complete,
            AngleTreatment::Exact,
            d(10.0),
        )
    };
    assert_eq!(
        run(GyroMount::Block).unwrap_err().to_string(),
        "platform.angle_error = 0.001: must be 0 with [gyroscopes] mount = \"block\"; a strapdown block has no angle sensor, its attitude comes from the gyros"
    );
    assert!(run(GyroMount::Platform).is_ok());
    let p = accelerometers(0.63);
    let bad = integrate_gyro(
        &p,
        &g,
        GyroMount::Block,
        Model::Complete,
        AngleTreatment::Exact,
        d(-1.0),
    );
    assert_eq!(
        bad.unwrap_err().to_string(),
        "run.duration = -1: must be a finite number of seconds >= 0"
    );
}
