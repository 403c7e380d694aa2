//! The per-step path makes no heap allocation (docs/performance.md): a counting global
//! allocator around `std::alloc::System` counts the allocations made while a flag is set,
//! and the flag is set only around the measured calls.
//!
//! Everything of this file runs in one `#[test]`, so no other test of this binary allocates
//! on another thread while the flag is up; the flag is thread-local besides, so the harness'
//! own threads are never counted.
#![allow(non_snake_case)]

mod common;
use common::*;
use hexapose::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::hint::black_box;

struct CountingAllocator;

thread_local! {
    /// true while the calls under test run on this thread
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    /// allocations (alloc, alloc_zeroed, realloc) seen while COUNTING
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn note_allocation() {
    // `try_with`: the allocator may be called while the thread-locals are torn down
    let _ = COUNTING.try_with(|counting| {
        if counting.get() {
            let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
        }
    });
}

unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note_allocation();
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note_allocation();
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note_allocation();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: CountingAllocator = CountingAllocator;

/// The number of heap allocations `f` makes on this thread.
fn allocations_in<R>(f: impl FnOnce() -> R) -> usize {
    ALLOCATIONS.with(|n| n.set(0));
    COUNTING.with(|c| c.set(true));
    let result = f();
    COUNTING.with(|c| c.set(false));
    black_box(result);
    ALLOCATIONS.with(|n| n.get())
}

#[test]
fn the_per_step_path_does_not_allocate() {
    // inputs are built before counting: only the calls of the core are measured
    let robot = sphere_robot();
    let (p_WF, planes) = (paper_footholds(), flat(6));
    let path = paper_path();
    let times = path.times(1000.0).unwrap();
    let mut q = [[0.0; 3]; 6];
    let mut fk = [FootKinematics { p_WT: Vec3::zeros(), p_WC: Vec3::zeros(), p_WA: Vec3::zeros(), R_WT: Mat3::identity() }; 6];
    let mut q_path = vec![[0.0; 3]; 6 * times.len()];

    // the counter works: a Vec allocates
    assert!(allocations_in(|| black_box(vec![1u8; 16])) >= 1, "the counting allocator counts nothing");

    // PosePath::at
    let n = allocations_in(|| {
        for t in times.iter() {
            black_box(path.at(black_box(t)));
        }
    });
    assert_eq!(n, 0, "PosePath::at allocated {n} times");

    // Robot::solve, each stateless correction, along the whole path
    for correction in [Correction::None, Correction::Paper, Correction::Holonomic] {
        let n = allocations_in(|| {
            for t in times.iter() {
                robot.solve(&path.at(t), &p_WF, &planes, correction, &mut q).unwrap();
                black_box(&q);
            }
        });
        assert_eq!(n, 0, "Robot::solve({}) allocated {n} times", correction.name());
    }

    // RollingState::new and step, 1 kHz along the path
    let n = allocations_in(|| {
        let mut state = RollingState::new(&robot, &path.at(0.0), &p_WF, &planes).unwrap();
        for t in times.iter().skip(1) {
            state.step(&robot, &path.at(t), &mut q).unwrap();
            black_box(&q);
        }
    });
    assert_eq!(n, 0, "RollingState allocated {n} times");

    // Robot::forward
    let n = allocations_in(|| {
        for t in times.iter() {
            robot.forward(&path.at(t), &q, &planes, &mut fk).unwrap();
            black_box(&fk);
        }
    });
    assert_eq!(n, 0, "Robot::forward allocated {n} times");

    // Robot::solve_path into the preallocated slice, every correction including rolling
    for correction in Correction::ALL {
        let n = allocations_in(|| {
            let solved =
                robot.solve_path(times.iter().map(|t| path.at(t)), &p_WF, &planes, correction, &mut q_path).unwrap();
            assert_eq!(solved, times.len());
            black_box(&q_path);
        });
        assert_eq!(n, 0, "Robot::solve_path({}) allocated {n} times", correction.name());
    }

    // walking: the offline walk (the controller fed its script) into the storage, and its
    // stance phases, each correction
    let commands = forward_walk();
    let spec = walk_spec(&robot, GaitKind::Tripod, &commands, &p_WF, 3.0, 500.0, 0.5);
    let mut walk = PlannedWalk::storage(&robot, &spec).unwrap();
    for correction in Correction::ALL {
        let n = allocations_in(|| walk.run(&robot, &spec, correction).unwrap());
        assert_eq!(n, 0, "walk::run({}) allocated {n} times", correction.name());
    }

    // the online controller: building it, and every step of a walk whose command changes,
    // with each correction (clamped steps included: an absurd speed, an unreachable height)
    for correction in Correction::ALL {
        let gait = GaitPattern::standard(&robot, GaitKind::Tripod, None).unwrap();
        let mut config = ControllerConfig::new(robot, correction, gait, 1000.0, 1.0, 0.03, 0.29, &p_WF).unwrap();
        // levelling on, fed a tilted ground's attitude (the least-squares ground fit included)
        config.levelling = Levelling::on();
        let tilt = hexapose::rotation::exp_so3(&Vec3::new(0.1, 0.15, 0.0));
        let mut walk = config.standing_command();
        walk.twist = Twist { forward: 0.05, sideways: 0.01, turn: 0.1 };
        let mut absurd = walk;
        absurd.twist.forward = 100.0;
        absurd.posture.height = 0.43;
        absurd.gait = GaitPattern::standard(&robot, GaitKind::Wave, None).unwrap();
        let stand = config.standing_command();
        let n = allocations_in(|| {
            let mut controller = Controller::new(&config).unwrap();
            for k in 0..4000 {
                let command = match k {
                    0..=1499 => &walk,
                    1500..=2499 => &absurd,
                    _ => &stand,
                };
                let measured = tilt * controller.state().X_WB.rotation;
                black_box(controller.step(command, if k % 2 == 0 { Some(&measured) } else { None }).joints());
            }
        });
        assert_eq!(n, 0, "Controller({}) allocated {n} times", correction.name());
        // with the contact signal: a step down ahead (searches, early touchdowns, presses)
        let n = allocations_in(|| {
            let mut controller = Controller::new(&config).unwrap();
            let mut loaded = [false; 6];
            for k in 0..4000 {
                let command = if k < 3000 { &walk } else { &stand };
                let s = controller.state();
                for (i, flag) in loaded.iter_mut().enumerate() {
                    let p = s.contacts[i];
                    *flag = p.z <= if p.x > 0.3 { -0.006 } else { 0.0 };
                }
                let measured = tilt * s.X_WB.rotation;
                black_box(controller.step_sensed(command, Some(&measured), Some(&loaded)).joints());
            }
        });
        assert_eq!(n, 0, "Controller({}) with contacts allocated {n} times", correction.name());
        // with the feet's loads: a 4 cm step ahead (hand-overs, presses, swings that rise)
        let n = allocations_in(|| {
            let mut controller = Controller::new(&config).unwrap();
            let mut loads = [0.0f64; 6];
            for k in 0..4000 {
                let command = if k < 3000 { &walk } else { &stand };
                let s = controller.state();
                for (i, f) in loads.iter_mut().enumerate() {
                    let p = s.contacts[i];
                    let gap = if p.x > 0.3 { 0.04 } else { 0.0 } - p.z;
                    *f = (2.0e4 * (gap + 1e-4)).clamp(0.0, 20.0);
                }
                black_box(controller.step_loaded(command, None, Some(&loads)).joints());
            }
        });
        assert_eq!(n, 0, "Controller({}) with loads allocated {n} times", correction.name());
        // with the sag feed-forward
        let mut sagging = config;
        sagging.sag = Some(SagModel::new(2.0, [0.03, 0.05, 0.05, 0.01], [200.0; 3], STANDARD_GRAVITY).unwrap());
        let n = allocations_in(|| {
            let mut controller = Controller::new(&sagging).unwrap();
            for _ in 0..1500 {
                black_box(controller.step(&walk, None).joint_commands());
            }
        });
        assert_eq!(n, 0, "Controller({}) with sag compensation allocated {n} times", correction.name());
    }

    // and the error paths: a typed error is a value, not a boxed message
    let high = Pose::new(Mat3::identity(), Vec3::new(0.0, 0.0, 0.6));
    let n = allocations_in(|| black_box(robot.solve(&high, &p_WF, &planes, Correction::Holonomic, &mut q)).is_err());
    assert_eq!(n, 0, "an error allocated {n} times");
}
