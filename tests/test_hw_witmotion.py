"""WitMotion WT901 / JY901 frames and the attitude conversion to the paper's convention."""

from __future__ import annotations

import math
import random

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import hexapose
from hexapose.hardware import CrcError, FrameError, ProtocolError
from hexapose.hardware import witmotion as wm


def h(text: str) -> bytes:
    return bytes.fromhex(text)


# WitMotion WT901 Datasheet, 5.1.4 "Angle Output" gives the layout, scale (x/32768*180 deg)
# and checksum (sum of the 10 bytes before it) but no worked frame; derived by hand:
# roll 90 deg = 16384 = 00 40, pitch -45 deg = -8192 = 00 E0, yaw 22.5 deg = 4096 = 00 10,
# version 0x0102 = 02 01; 55+53+00+40+00+E0+00+10+02+01 = 0x1DB -> DB.
ANGLE = h("55 53 00 40 00 E0 00 10 02 01 DB")
# 5.1.2 "Acceleration Output", by hand: az = 1 g = 2048 = 00 08, T = 25.00 degC = 2500 = C4 09;
# 55+51+08+C4+09 = 0x17B -> 7B.
ACCEL = h("55 51 00 00 00 00 00 08 C4 09 7B")
# 5.1.3 "Angular Velocity Output", by hand: wz = -1 = FF FF; 55+52+FF+FF = 0x2A5 -> A5.
GYRO = h("55 52 00 00 00 00 FF FF 00 00 A5")


def test_hand_derived_angle_frame():
    s = wm.decode_angle(wm.decode_frame(ANGLE))
    assert math.degrees(s.roll) == pytest.approx(90.0, abs=1e-12)
    assert math.degrees(s.pitch) == pytest.approx(-45.0, abs=1e-12)
    assert math.degrees(s.yaw) == pytest.approx(22.5, abs=1e-12)
    assert s.version == 0x0102
    assert wm.angle_frame(math.pi / 2, -math.pi / 4, math.pi / 8, version=0x0102) == ANGLE
    assert wm.decode_frame(ACCEL).values == (0, 0, 2048, 2500)
    assert wm.decode_frame(GYRO).values == (0, 0, -1, 0)


def test_angle_encoding_wraps_and_refuses_non_finite():
    # +180 deg is the same attitude as -180 deg, which is the only one int16 can carry
    assert wm.decode_angle(wm.decode_frame(wm.angle_frame(math.pi, 0, 0))).roll == -math.pi
    for bad in (math.nan, math.inf):
        with pytest.raises(FrameError):
            wm.angle_frame(bad, 0.0, 0.0)
    with pytest.raises(FrameError):
        wm.frame(0x53, (0, 0, 0, 40000))
    with pytest.raises(FrameError):
        wm.frame(0x40, (0, 0, 0, 0))


def test_parser_skips_other_frames_and_resyncs_byte_by_byte():
    bad = bytearray(ANGLE)
    bad[4] ^= 0x04
    # 55 55 53 ... : a stray 0x55 right before a header; 55 00: header with a bad type
    stream = (b"\x55" + ACCEL + b"\x55\x00\x13" + GYRO + bytes(bad) + b"\x55" + ANGLE
              + ACCEL[:5])
    parser = wm.FrameParser()
    got = []
    for b in stream:
        got += parser.feed(bytes([b]))
    assert len(got) == 1 and got[0].version == 0x0102
    assert parser.checksum_errors >= 1
    assert parser.other_frames == {wm.ACCELERATION: 1, wm.ANGULAR_RATE: 1}
    got = parser.feed(ACCEL[5:] + ANGLE)  # the cut frame completes
    assert len(got) == 1 and parser.other_frames[wm.ACCELERATION] == 2


def test_bad_checksum_is_a_crc_error():
    bad = bytearray(ANGLE)
    bad[-1] ^= 1
    with pytest.raises(CrcError):
        wm.decode_frame(bytes(bad))


@settings(max_examples=300, deadline=None)
@given(roll=st.floats(-math.pi, math.pi * 0.999), pitch=st.floats(-math.pi / 2, math.pi / 2),
       yaw=st.floats(-math.pi, math.pi * 0.999), version=st.integers(-32768, 32767))
def test_angle_round_trip(roll, pitch, yaw, version):
    s = wm.decode_angle(wm.decode_frame(wm.angle_frame(roll, pitch, yaw, version)))
    half = wm.ANGLE_SCALE_RAD / 2 + 1e-12
    for got, want in ((s.roll, roll), (s.pitch, pitch), (s.yaw, yaw)):
        assert abs(got - want) <= half
    assert s.version == version


@settings(max_examples=200, deadline=None)
@given(samples=st.lists(st.tuples(st.integers(-32768, 32767), st.integers(-32768, 32767),
                                  st.integers(-32768, 32767)), max_size=8),
       noise=st.lists(st.binary(max_size=15), min_size=9, max_size=9),
       seed=st.integers(0, 2**32 - 1))
def test_parser_finds_every_frame_between_garbage(samples, noise, seed):
    stream = bytearray(noise[0])
    for k, (r, p, y) in enumerate(samples):
        stream += wm.frame(wm.ANGLE, (r, p, y, k)) + wm.frame(wm.ACCELERATION, (r, p, y, 0))
        stream += noise[k + 1]
    parser = wm.FrameParser()
    rng = random.Random(seed)
    got = []
    pos = 0
    while pos < len(stream):
        n = rng.randint(1, 20)
        got += parser.feed(bytes(stream[pos:pos + n]))
        pos += n
    want = [(r * wm.ANGLE_SCALE_RAD, p * wm.ANGLE_SCALE_RAD, y * wm.ANGLE_SCALE_RAD, k)
            for k, (r, p, y) in enumerate(samples)]
    it = iter([(g.roll, g.pitch, g.yaw, g.version) for g in got])
    assert all(any(x == w for x in it) for w in want)  # in order, none lost


@settings(max_examples=300, deadline=None)
@given(data=st.binary(max_size=300))
def test_parser_and_decoder_on_garbage(data):
    parser = wm.FrameParser()
    parser.feed(data)
    # at most one whole frame kept: a frame of another type than the angle waits for the next
    # frame's header to be taken (`confirmed_by_next`); hypothesis found b"UP" + 9 zeros
    assert len(parser._buf) <= wm.FRAME_LENGTH
    try:
        wm.decode_frame(data)
    except ProtocolError:
        pass


@settings(max_examples=200, deadline=None)
@given(index=st.integers(0, 10), bit=st.integers(0, 7))
def test_single_bit_flips_and_truncation_are_caught(index, bit):
    bad = bytearray(ANGLE)
    bad[index] ^= 1 << bit
    with pytest.raises(ProtocolError):
        wm.decode_frame(bytes(bad))
    assert wm.FrameParser().feed(bytes(bad)) == []
    with pytest.raises(FrameError):
        wm.decode_frame(ANGLE[:index])


# ---------------------------------------------------------------- attitude conversion

def _rx(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _ry(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def _rz(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def sample(roll=0.0, pitch=0.0, yaw=0.0):
    return wm.AngleSample(roll=roll, pitch=pitch, yaw=yaw, version=0)


def test_single_axis_cases_by_hand():
    conv = wm.AttitudeConverter()
    a = 0.2
    # sensor roll about its X (= body forward) is the paper's roll
    np.testing.assert_allclose(conv.paper(sample(roll=a)), [0, a, 0], atol=1e-12)
    # the sensor's positive pitch about Y (left) lowers the nose: paper pitch is negative
    np.testing.assert_allclose(conv.paper(sample(pitch=a)), [0, 0, -a], atol=1e-12)
    np.testing.assert_allclose(conv.paper(sample(yaw=a)), [a, 0, 0], atol=1e-12)
    # mounted backwards (sensor X to the rear: R_SB = Rz(pi)): the signs of roll and pitch flip
    back = wm.AttitudeConverter(_rz(math.pi))
    np.testing.assert_allclose(back.paper(sample(roll=a)), [math.pi, -a, 0], atol=1e-12)
    np.testing.assert_allclose(back.paper(sample(roll=a))[1:], [-a, 0], atol=1e-12)
    np.testing.assert_allclose(back.paper(sample(pitch=a))[1:], [0, a], atol=1e-12)
    # the same mounting given as Euler angles
    same = wm.AttitudeConverter.from_mount_euler([180.0, 0.0, 0.0], degrees=True)
    np.testing.assert_allclose(same.R_SB, _rz(math.pi), atol=1e-12)


@settings(max_examples=200, deadline=None)
@given(roll=st.floats(-3.0, 3.0), pitch=st.floats(-1.5, 1.5), yaw=st.floats(-3.0, 3.0),
       mount=st.tuples(st.floats(-3.0, 3.0), st.floats(-1.5, 1.5), st.floats(-3.0, 3.0)))
def test_conversion_matches_hand_matrices(roll, pitch, yaw, mount):
    R_SB = _rz(mount[0]) @ _rx(mount[1]) @ _ry(mount[2])
    conv = wm.AttitudeConverter(R_SB)
    paper = conv.paper(sample(roll, pitch, yaw))
    # the documented Z-Y-X order, written out: R_W_S = Rz(yaw) Ry(pitch) Rx(roll)
    want = _rz(yaw) @ _ry(pitch) @ _rx(roll) @ R_SB
    got = hexapose.Pose.from_euler([0, 0, 0], paper, convention="paper").rotation
    np.testing.assert_allclose(got, want, atol=1e-9)


def test_tare_zeroes_heading_only():
    conv = wm.AttitudeConverter()
    s = sample(roll=0.1, pitch=-0.05, yaw=0.7)
    before = conv.paper(s)
    conv.tare(s)
    after = conv.paper(s)
    np.testing.assert_allclose(after, [0.0, before[1], before[2]], atol=1e-12)
    # level: headings after a tare are relative to the tared one
    conv.tare(sample(yaw=0.7))
    np.testing.assert_allclose(conv.paper(sample(yaw=0.9)), [0.2, 0, 0], atol=1e-12)


def test_mounting_must_be_a_rotation():
    with pytest.raises(hexapose.HexaposeError):
        wm.AttitudeConverter(np.diag([1.0, 1.0, -1.0]))


def test_a_stray_header_byte_before_a_frame_does_not_swallow_it():
    # 55 before an angle frame numbered 3 after a zero sample: 55 55 53 0 0 0 0 0 0 3 0 is a
    # type-55 frame whose 8-bit checksum passes, made of the real frame's own bytes (Hypothesis
    # found it: the frame was lost); it is taken only when a header follows it, which here it
    # does not, so the search goes on one byte later and finds the real one
    stream = (wm.frame(wm.ANGLE, (0, 0, 0, 2)) + wm.frame(wm.ACCELERATION, (0, 0, 0, 0)) + b"\x55"
              + wm.frame(wm.ANGLE, (0, 0, 0, 3)) + wm.frame(wm.ACCELERATION, (0, 0, 0, 0)))
    parser = wm.FrameParser()
    got = parser.feed(stream)
    assert [g.version for g in got] == [2, 3]
    assert parser.frame_errors >= 1 and parser.other_frames[wm.ACCELERATION] == 1  # the last one waits


def test_an_angle_frame_is_returned_at_once_and_another_kind_waits_for_the_next_header():
    parser = wm.FrameParser()
    assert len(parser.feed(wm.frame(wm.ANGLE, (1, 2, 3, 0)))) == 1  # no wait for what follows
    assert parser.feed(wm.frame(wm.ACCELERATION, (0, 0, 0, 0))) == [] and not parser.other_frames
    parser.feed(b"\x55")  # the next frame's header: the acceleration frame is taken
    assert parser.other_frames[wm.ACCELERATION] == 1
