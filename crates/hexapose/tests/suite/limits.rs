//! Size limits: a trajectory or walk too long for memory is an error before anything is
//! allocated, never an abort, whatever the numbers (huge, overflowing, at the edge).
#![allow(non_snake_case)]

use crate::common::*;
use hexapose::*;

#[test]
fn sample_times_at_the_limit_are_accepted_and_one_more_is_refused_with_the_numbers() {
    let rate = 1000.0;
    let at_limit = SampleTimes::new((MAX_SAMPLES - 1) as f64 / rate, rate).unwrap();
    assert_eq!(at_limit.len(), MAX_SAMPLES);
    match SampleTimes::new(MAX_SAMPLES as f64 / rate, rate) {
        Err(Error::TooManySamples { duration_s, rate_hz, samples, limit }) => {
            assert_eq!((duration_s, rate_hz, limit), (MAX_SAMPLES as f64 / rate, rate, MAX_SAMPLES));
            assert_eq!(samples, (MAX_SAMPLES + 1) as f64);
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn huge_rates_and_durations_are_refused_without_overflow() {
    // 1e9 Hz for the paper's 4 s (the `hexapose plan --rate 1e9` abort), and products that
    // overflow a double or a usize
    for (duration, rate) in [(4.0, 1e9), (1e9, 1000.0), (1e300, 1e300), (f64::MAX, 2.0)] {
        let err = SampleTimes::new(duration, rate).unwrap_err();
        assert!(matches!(err, Error::TooManySamples { limit: MAX_SAMPLES, .. }), "{duration} {rate}: {err:?}");
        let message = err.to_string();
        assert!(message.contains("MAX_SAMPLES") && message.contains("at most"), "{message}");
    }
    let path = paper_path();
    assert!(matches!(path.times(1e9), Err(Error::TooManySamples { .. })));
}

#[test]
fn the_limit_error_suggests_a_rate_and_a_duration_that_pass() {
    let err = SampleTimes::new(4.0, 1e9).unwrap_err();
    let message = err.to_string();
    // "lower the rate to at most 249999.750 Hz or the duration to at most 0.001 s"
    assert!(message.contains("249999.750 Hz") && message.contains("0.001 s"), "{message}");
    assert_eq!(SampleTimes::new(4.0, 249999.75).unwrap().len(), MAX_SAMPLES);
}

#[test]
fn a_walk_too_long_for_memory_is_refused_before_its_storage_is_sized() {
    let robot = sphere_robot();
    let footholds = paper_footholds();
    let commands = forward_walk();
    let long = walk_spec(&robot, GaitKind::Tripod, &commands, &footholds, 1e9, 1000.0, 0.5);
    assert!(matches!(long.sample_capacity(), Err(Error::TooManySamples { .. })));
    assert!(matches!(PlannedWalk::new(&robot, &long), Err(StepError { error: Error::TooManySamples { .. }, .. })));
}

#[test]
fn an_invalid_cycle_time_is_refused_before_any_storage_is_sized() {
    let robot = sphere_robot();
    let footholds = paper_footholds();
    let commands = forward_walk();
    let mut s = walk_spec(&robot, GaitKind::Tripod, &commands, &footholds, 4.0, 500.0, 0.5);
    // a cycle time of 1e-300 s would swing for less than a control period; NaN is no time
    for cycle_time in [1e-300, f64::NAN, -1.0] {
        s.cycle_time = cycle_time;
        assert!(s.check(&robot).is_err(), "{cycle_time}");
        assert!(PlannedWalk::new(&robot, &s).is_err(), "{cycle_time}");
    }
}

#[test]
fn a_rate_below_one_sample_per_move_still_samples_its_start_and_its_end() {
    for rate in [1e-300, 0.1, 1.0 / 4.0 - 1e-12] {
        let t = SampleTimes::new(4.0, rate).unwrap();
        assert_eq!(t.len(), 2, "{rate}");
        assert_eq!((t.get(0), t.get(1)), (0.0, 4.0));
    }
    // a duration of 0 is one instant
    assert_eq!(SampleTimes::new(0.0, 1000.0).unwrap().len(), 1);
}

#[test]
fn huge_numbers_in_the_limit_error_are_short() {
    let message = SampleTimes::new(1e303, 1000.0).unwrap_err().to_string();
    assert!(message.starts_with("1.0000e303 s at 1000 Hz is 1.0000e306 samples"), "{message}");
    assert!(message.len() < 300, "{message}");
}
