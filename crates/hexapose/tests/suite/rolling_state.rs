//! `RollingState` writes a step into a spare set of contacts and keeps the last set until the
//! step succeeds (docs/performance.md, sixth round): a step that fails at a later leg, after the
//! earlier legs were solved, leaves the state exactly as it was, and what follows is the same
//! to the bit as from a state that never tried it.
#![allow(non_snake_case)]

use crate::common::*;
use hexapose::*;

#[test]
fn a_rolling_step_that_fails_at_the_last_leg_leaves_every_contact_and_what_follows() {
    let feet = paper_footholds();
    let start = stance_pose();
    let planes = [GroundPlane::FLAT; 6];
    // leg 5's coxa held within 0.1 mrad of its stance angle: a small turn of the body solves
    // legs 0 to 4 and then fails at leg 5
    let loose = paper_robot(FootShape::Sphere { radius: 0.010 });
    let q0 = RollingState::new(&loose, &start, &feet, &planes).unwrap().contacts()[5].q[0];
    let mut legs = paper_legs();
    legs[5].limits[0] = [q0 - 1e-4, q0 + 1e-4];
    let robot = Robot::new(&legs, FootShape::Sphere { radius: 0.010 }).unwrap();

    let mut state = RollingState::new(&robot, &start, &feet, &planes).unwrap();
    let mut q = [[0.0; 3]; 6];
    // a few steps down first (the coxa angles stay), so that the spare set holds contacts of
    // its own
    let mut p = start;
    for _ in 0..3 {
        p.position.z -= 1e-4;
        state.step(&robot, &p, &mut q).unwrap();
    }
    let before = state;
    let mut turned = p;
    turned.rotation = hexapose::rotation::rot_z(0.01) * p.rotation;
    match state.step(&robot, &turned, &mut q) {
        Err(Error::JointLimit { leg: 5, .. }) => {}
        other => panic!("expected leg 5's joint limit, got {other:?}"),
    }
    assert_eq!(state, before);
    assert_eq!(state.contacts(), before.contacts());
    let mut shown = [[0.0; 3]; 6];
    state.joint_angles(&mut shown);
    let mut shown_before = [[0.0; 3]; 6];
    before.joint_angles(&mut shown_before);
    assert_eq!(shown, shown_before);

    // the same next steps from both: the same angles and contacts, to the bit
    let mut untouched = before;
    let (mut q_a, mut q_b) = ([[0.0; 3]; 6], [[0.0; 3]; 6]);
    for _ in 0..5 {
        p.position.z -= 1e-4;
        state.step(&robot, &p, &mut q_a).unwrap();
        untouched.step(&robot, &p, &mut q_b).unwrap();
        for (a, b) in q_a.iter().flatten().zip(q_b.iter().flatten()) {
            assert_eq!(a.to_bits(), b.to_bits());
        }
        assert_eq!(state.contacts(), untouched.contacts());
    }
}
