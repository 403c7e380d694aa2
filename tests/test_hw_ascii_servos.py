"""SSC-32, Pololu Maestro and LX-16A codecs: documented examples, round trips, hostile input."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hexapose.hardware import CommandCheckError, CrcError, FrameError, ProtocolError
from hexapose.hardware import lx16a, maestro, ssc32


def h(text: str) -> bytes:
    return bytes.fromhex(text)


# ---------------------------------------------------------------- SSC-32

def test_ssc32_documented_group_move():
    # Lynxmotion SSC-32U User Guide, "Servo Move or Group Move", example
    # "#5 P1600 #10 P750 T2500 <cr>": servos 5 and 10 arrive together after 2.5 s
    assert ssc32.group_move({5: 1600, 10: 750}, 2500, spaced=True) == b"#5 P1600 #10 P750 T2500\r"
    assert ssc32.group_move({5: 1600, 10: 750}, 2500) == b"#5P1600#10P750T2500\r"
    move = ssc32.parse_group_move(b"#5 P1600 #10 P750 T2500\r")
    assert move.pulses_us == {5: 1600, 10: 750} and move.time_ms == 2500
    # same guide, single servo without time: "#5 P1600 <cr>"
    assert ssc32.group_move([(5, 1600)]) == b"#5P1600\r"


def test_ssc32_encoder_refuses_out_of_range():
    for bad in ({32: 1500}, {0: 499}, {0: 2501}, {0: 1500.0}, {-1: 1500}):
        with pytest.raises(CommandCheckError):
            ssc32.group_move(bad, 100)
    with pytest.raises(CommandCheckError):
        ssc32.group_move({0: 1500}, 0)
    with pytest.raises(CommandCheckError):
        ssc32.group_move({0: 1500}, 65536)
    with pytest.raises(CommandCheckError):
        ssc32.group_move({0: 1000}, 10, limits_us=(1100, 1900))
    with pytest.raises(FrameError):
        ssc32.group_move([(3, 1500), (3, 1600)], 10)
    with pytest.raises(FrameError):
        ssc32.group_move({}, 10)


@settings(max_examples=200, deadline=None)
@given(pulses=st.dictionaries(st.integers(0, 31), st.integers(500, 2500), min_size=1,
                              max_size=32),
       time_ms=st.none() | st.integers(1, 65535), spaced=st.booleans())
def test_ssc32_round_trip(pulses, time_ms, spaced):
    line = ssc32.group_move(pulses, time_ms, spaced=spaced)
    move = ssc32.parse_group_move(line)
    assert move.pulses_us == pulses and move.time_ms == time_ms


def test_ssc32_stream_parser_resyncs_on_cr():
    parser = ssc32.CommandParser(max_line=64)
    good = ssc32.group_move({1: 1500, 2: 1600}, 20)
    stream = b"junk#\r" + good + b"#99P1500\r" + b"x" * 200 + b"\r" + good
    got = []
    for k in range(0, len(stream), 5):
        got += parser.feed(stream[k:k + 5])
    assert [m.pulses_us for m in got] == [{1: 1500, 2: 1600}] * 2
    assert parser.bad_lines == 3


@settings(max_examples=300, deadline=None)
@given(data=st.binary(max_size=200))
def test_ssc32_parsers_never_raise_other_errors(data):
    try:
        ssc32.parse_group_move(data)
    except ProtocolError:
        pass
    parser = ssc32.CommandParser(max_line=64)
    parser.feed(data)
    assert len(parser._line) <= 64


# ---------------------------------------------------------------- Maestro

def test_maestro_documented_examples():
    # Pololu Maestro User's Guide, 5.e "Serial Servo Commands", Set Target (compact):
    # channel 2 to 1500 us = 6000 quarter-us -> 0x84, 0x02, 0x70, 0x2E
    assert maestro.set_target(2, 6000) == h("84 02 70 2E")
    # same section, Set Multiple Targets: channel 3 to 1500 us and channel 4 to 2000 us
    # -> 0x9F, 0x02, 0x03, 0x70, 0x2E, 0x40, 0x3E
    assert maestro.set_multiple_targets(3, [6000, 8000]) == h("9F 02 03 70 2E 40 3E")
    # Pololu protocol (5.c): 0xAA, device number, command with bit 7 cleared, data; derived
    # by hand from that rule for device 12
    assert maestro.pololu(12, maestro.set_target(2, 6000)) == h("AA 0C 04 02 70 2E")
    assert maestro.get_position(2) == h("90 02")
    # Get Position reply is low byte, high byte (8 bits each): 6000 = 0x1770
    assert maestro.decode_position_reply(h("70 17")) == 6000


def test_maestro_encoder_refuses_out_of_range():
    with pytest.raises(CommandCheckError):
        maestro.set_target(24, 6000)
    with pytest.raises(CommandCheckError):
        maestro.set_target(0, 1999)  # below the default 500 us
    with pytest.raises(CommandCheckError):
        maestro.set_target(0, 6000.5)
    with pytest.raises(CommandCheckError):
        maestro.set_target(0, 0)
    with pytest.raises(FrameError):
        maestro.set_multiple_targets(20, [6000] * 5)
    with pytest.raises(FrameError):
        maestro.set_multiple_targets(0, [])


@settings(max_examples=200, deadline=None)
@given(first=st.integers(0, 23), data=st.data())
def test_maestro_round_trip(first, data):
    targets = data.draw(st.lists(st.integers(2000, 10000), min_size=1, max_size=24 - first))
    parser = maestro.CommandParser()
    got = parser.feed(maestro.set_multiple_targets(first, targets)
                      + maestro.set_target(first, targets[0]))
    assert [(t.channel, t.target_qus) for t in got] == (
        [(first + k, t) for k, t in enumerate(targets)] + [(first, targets[0])])


def test_maestro_parser_resyncs_on_command_bytes():
    parser = maestro.CommandParser()
    # a Set Target cut short by the next command, stray data bytes, an unknown command
    got = parser.feed(h("84 02 70") + h("84 05 70 2E") + h("11 22") + h("A1") + h("84 01 40 3E"))
    assert [(t.channel, t.target_qus) for t in got] == [(5, 6000), (1, 8000)]
    assert parser.bad_commands == 1 and parser.discarded_bytes == 3


@settings(max_examples=300, deadline=None)
@given(data=st.binary(max_size=200))
def test_maestro_parser_never_raises(data):
    parser = maestro.CommandParser()
    for t in parser.feed(data):
        assert 0 <= t.channel < 24 and 0 <= t.target_qus < 2**14
    try:
        maestro.decode_position_reply(data)
    except ProtocolError:
        pass


# ---------------------------------------------------------------- LX-16A

# Hiwonder "LX-16A Bus Servo Communication Protocol" gives the format and checksum rule but
# no worked frame; this one is derived by hand: id 1, SERVO_MOVE_TIME_WRITE (1, length 7),
# position 500 = F4 01, time 1000 ms = E8 03; 01+07+01+F4+01+E8+03 = 0x1E9, ~0xE9 = 0x16.
LX_MOVE = h("55 55 01 07 01 F4 01 E8 03 16")
# SERVO_POS_READ (28 = 0x1C, length 3) of id 1: ~(01+03+1C) = ~0x20 = 0xDF
LX_POS_READ = h("55 55 01 03 1C DF")
# reply of id 1, position 500: 01+05+1C+F4+01 = 0x117, ~0x17 = 0xE8
LX_POS_REPLY = h("55 55 01 05 1C F4 01 E8")


def test_lx16a_hand_derived_frames():
    assert lx16a.move_time_write(1, 500, 1000) == LX_MOVE
    assert lx16a.pos_read(1) == LX_POS_READ
    assert lx16a.frame(1, lx16a.POS_READ, (500).to_bytes(2, "little")) == LX_POS_REPLY
    f = lx16a.decode_frame(LX_POS_REPLY)
    assert (f.servo_id, f.cmd, lx16a.decode_position(f)) == (1, 28, 500)
    # the position reply is signed: a servo pushed past 0 reports a negative value
    neg = lx16a.decode_frame(lx16a.frame(3, lx16a.POS_READ, (-20).to_bytes(2, "little", signed=True)))
    assert lx16a.decode_position(neg) == -20
    assert lx16a.UNITS_PER_RAD == pytest.approx(1000 / (240 * 3.141592653589793 / 180))


def test_lx16a_encoder_refuses_out_of_range():
    for args in ((1, 1001, 100), (1, -1, 100), (1, 500, 30001), (255, 500, 10), (1, 500.0, 10)):
        with pytest.raises(CommandCheckError):
            lx16a.move_time_write(*args)
    with pytest.raises(CommandCheckError):
        lx16a.move_time_write(1, 100, 10, limits=(200, 800))


def test_lx16a_parser_resyncs_and_counts_bad_checksums():
    bad = bytearray(LX_POS_REPLY)
    bad[5] ^= 0x10
    parser = lx16a.FrameParser()
    stream = b"\x55\x00\x55" + bytes(bad) + LX_POS_REPLY + b"\x55\x55\x01\xff" + LX_MOVE
    got = []
    for b in stream:
        got += parser.feed(bytes([b]))
    assert [(f.servo_id, f.cmd) for f in got] == [(1, 28), (1, 1)]
    # frame errors: "55 55 55 01" (the stray 55 taken as a header, id 0x55, length 1) and
    # "55 55 01 FF" (length 255)
    assert parser.checksum_errors == 1 and parser.frame_errors == 2


@settings(max_examples=200, deadline=None)
@given(servo_id=st.integers(0, 253), position=st.integers(0, 1000),
       time_ms=st.integers(0, 30000))
def test_lx16a_round_trip(servo_id, position, time_ms):
    f = lx16a.decode_frame(lx16a.move_time_write(servo_id, position, time_ms))
    assert f.servo_id == servo_id and f.cmd == lx16a.MOVE_TIME_WRITE
    assert int.from_bytes(f.params[:2], "little") == position
    assert int.from_bytes(f.params[2:], "little") == time_ms


@settings(max_examples=300, deadline=None)
@given(data=st.binary(max_size=200), index=st.integers(0, 9), bit=st.integers(0, 7))
def test_lx16a_hostile_input(data, index, bit):
    parser = lx16a.FrameParser()
    parser.feed(data)
    assert len(parser._buf) <= 10
    try:
        lx16a.decode_frame(data)
    except ProtocolError:
        pass
    flipped = bytearray(LX_MOVE)
    flipped[index] ^= 1 << bit
    with pytest.raises(ProtocolError):
        lx16a.decode_frame(bytes(flipped))
    for n in range(len(LX_MOVE)):
        with pytest.raises(FrameError):
            lx16a.decode_frame(LX_MOVE[:n])


def test_lx16a_checksum_error_class():
    bad = bytearray(LX_MOVE)
    bad[-1] ^= 0xFF
    with pytest.raises(CrcError):
        lx16a.decode_frame(bytes(bad))
