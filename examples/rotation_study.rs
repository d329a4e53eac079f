//! Issue 14, validations 1, 2 and 3, at each resolution. A layer at rest in a tank pitched by a
//! steady angle: the surface slope in tank axes against tan theta, the moment about the pivot
//! against the tilted layer's hydrostatic moment (eq. 83) and the sloshing moment against that
//! less the built layer's. The metre tank pitched harmonically below and above its first
//! resonance: the moment against linear potential theory (eq. 85). The 3D tank turning steadily
//! about its vertical centre line: the surface against the forced vortex (eq. 87). Prints the
//! markdown tables of docs/validation.md section 9:
//!
//!     cargo run --release --example rotation_study [-- --along 20,40,80 --degrees 5,20 --vortex 12,16,24]

use clap::Parser;
use slosh::studies::scenes::{pitched_harmonically, pitched_tank, spinning_tank};
use slosh::studies::validation::{forced_vortex, pitch_response, steady_tilt};

#[derive(Parser)]
struct Options {
    /// Particles along the tank length, comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "20,40")]
    along: Vec<f64>,
    /// Pitch angles [degrees], comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "5,20")]
    degrees: Vec<f64>,
    /// Forcing frequencies of the pitch excitation over the first mode's, with the forcing
    /// periods each runs, RATIO:PERIODS comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "0.5:16,1.3:12")]
    pitch: Vec<String>,
    /// Particles along the 3D spinning tank's length, comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "12,16")]
    vortex: Vec<f64>,
    /// The spinning tank's rate [rad/s].
    #[arg(long, default_value_t = 6.0)]
    spin: f64,
}

fn main() {
    let options = Options::parse();
    println!(
        "| dx | pitch | slope / tan theta - 1 | moment / eq. 83 - 1 | sloshing moment / eq. 83 less the built layer's - 1 | wall time [s] |"
    );
    println!("| --- | --- | --- | --- | --- | --- |");
    for &along in &options.along {
        for &degrees in &options.degrees {
            let start = std::time::Instant::now();
            let r = steady_tilt(&pitched_tank(along), degrees.to_radians(), 4.0).expect("the pitched tank runs");
            println!(
                "| L/{along} | {degrees} deg | {:+.3} % | {:+.3} % | {:+.3} % | {:.0} |",
                100.0 * (r.slope / r.expected_slope - 1.0),
                100.0 * (r.moment / r.expected_moment - 1.0),
                100.0 * (r.sloshing_moment / r.expected_sloshing_moment - 1.0),
                start.elapsed().as_secs_f64()
            );
        }
    }
    println!();
    println!(
        "| dx | Omega / omega_1 | periods | moment in phase [N m] | in quadrature [N m] | eq. 85 [N m] | deviation | wall time [s] |"
    );
    println!("| --- | --- | --- | --- | --- | --- | --- | --- |");
    for &along in &options.along {
        for case in &options.pitch {
            let (ratio, periods) = case.split_once(':').expect("RATIO:PERIODS");
            let (ratio, periods): (f64, f64) = (ratio.parse().expect("a ratio"), periods.parse().expect("periods"));
            let start = std::time::Instant::now();
            let r = pitch_response(&pitched_harmonically(along, ratio, periods)).expect("the pitched tank runs");
            println!(
                "| L/{along} | {ratio} | {periods} | {:.5} | {:.5} | {:.5} | {:+.2} % | {:.0} |",
                r.in_phase,
                r.quadrature,
                r.expected,
                100.0 * (r.in_phase / r.expected - 1.0),
                start.elapsed().as_secs_f64()
            );
        }
    }
    println!();
    println!(
        "| dx | worst deviation / rise at the wall | curvature / omega^2 / (2 g) - 1 | z_0 [mm] | eq. 87 [mm] | wall time [s] |"
    );
    println!("| --- | --- | --- | --- | --- | --- |");
    for &along in &options.vortex {
        let start = std::time::Instant::now();
        let v = forced_vortex(&spinning_tank(along, options.spin)).expect("the spinning tank runs");
        println!(
            "| L/{along} | {:.2} % | {:+.2} % | {:.2} | {:.2} | {:.0} |",
            100.0 * v.worst_deviation / v.wall_rise,
            100.0 * (v.curvature - 1.0),
            1e3 * v.centre,
            1e3 * v.expected_centre,
            start.elapsed().as_secs_f64()
        );
    }
}
