"""DYNAMIXEL Protocol 2.0 codec: the e-Manual's example packets, round trips, hostile input."""

from __future__ import annotations

import random

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hexapose.hardware import CommandCheckError, CrcError, FrameError, ProtocolError, ServoStatusError
from hexapose.hardware import dynamixel2 as dx


def h(text: str) -> bytes:
    return bytes.fromhex(text)


# ROBOTIS e-Manual, "DYNAMIXEL Protocol 2.0", instruction examples (Ping, Read, Write, Sync
# Write, Reboot, Factory Reset sections: "Example" instruction and status packets).
PING_1 = h("FF FF FD 00 01 03 00 01 19 4E")  # Ping example: instruction to id 1
PING_1_STATUS = h("FF FF FD 00 01 07 00 55 00 06 04 26 65 5D")  # model 1030, firmware 38
PING_2_STATUS = h("FF FF FD 00 02 07 00 55 00 06 04 26 6F 6D")  # broadcast ping, id 2
PING_BROADCAST = h("FF FF FD 00 FE 03 00 01 31 42")
READ_1 = h("FF FF FD 00 01 07 00 02 84 00 04 00 1D 15")  # Present Position, 4 bytes
READ_1_STATUS = h("FF FF FD 00 01 08 00 55 00 A6 00 00 00 8C C0")  # position 166
WRITE_1 = h("FF FF FD 00 01 09 00 03 74 00 00 02 00 00 CA 89")  # Goal Position 512
WRITE_1_STATUS = h("FF FF FD 00 01 04 00 55 00 A1 0C")
SYNC_WRITE = h("FF FF FD 00 FE 11 00 83 74 00 04 00 01 96 00 00 00 02 AA 00 00 00 82 87")
REBOOT_1 = h("FF FF FD 00 01 03 00 08 2F 4E")
FACTORY_RESET_1 = h("FF FF FD 00 01 04 00 06 01 A1 E6")  # option 0x01: all but id

DOCUMENTED = [PING_1, PING_1_STATUS, PING_2_STATUS, PING_BROADCAST, READ_1, READ_1_STATUS,
              WRITE_1, WRITE_1_STATUS, SYNC_WRITE, REBOOT_1, FACTORY_RESET_1]


def test_crc_of_every_documented_packet():
    # e-Manual, Protocol 2.0, "CRC": the last two bytes are crc16 of all before, LE
    for packet in DOCUMENTED:
        assert dx.crc16(packet[:-2]) == int.from_bytes(packet[-2:], "little"), packet.hex(" ")


def test_crc_check_value():
    # the CRC-16/BUYPASS (poly 0x8005, init 0, no reflection) check value of "123456789"
    # is 0xFEE8 (the standard CRC catalogue's check value for that parameter set)
    assert dx.crc16(b"123456789") == 0xFEE8
    # continuing over a split gives the same result
    assert dx.crc16(b"56789", dx.crc16(b"1234")) == 0xFEE8


def test_documented_instruction_packets():
    assert dx.ping(1) == PING_1
    assert dx.ping(dx.BROADCAST_ID) == PING_BROADCAST
    assert dx.read(1, dx.ADDR_PRESENT_POSITION, 4) == READ_1
    assert dx.write(1, dx.ADDR_GOAL_POSITION, (512).to_bytes(4, "little")) == WRITE_1
    assert dx.sync_write_goal_position({1: 150, 2: 170}) == SYNC_WRITE
    assert dx.sync_write_goal_position([(1, 150), (2, 170)]) == SYNC_WRITE
    assert dx.instruction_packet(1, dx.REBOOT) == REBOOT_1
    assert dx.instruction_packet(1, dx.FACTORY_RESET, b"\x01") == FACTORY_RESET_1


def test_documented_status_packets():
    s = dx.decode_status(PING_1_STATUS)
    assert (s.servo_id, s.error, s.ok) == (1, 0, True)
    assert int.from_bytes(s.params[:2], "little") == 1030 and s.params[2] == 0x26
    assert dx.decode_status(PING_2_STATUS).servo_id == 2
    r = dx.decode_status(READ_1_STATUS)
    assert r.u32() == 166
    w = dx.decode_status(WRITE_1_STATUS)
    assert w.params == b"" and w.ok
    for packet, servo_id, error, params in [(PING_1_STATUS, 1, 0, h("06 04 26")),
                                            (READ_1_STATUS, 1, 0, h("A6 00 00 00")),
                                            (WRITE_1_STATUS, 1, 0, b"")]:
        assert dx.status_packet(servo_id, error, params) == packet


def test_torque_enable_is_a_one_byte_write_at_64():
    p = dx.decode_packet(dx.torque_enable(7, True))
    assert (p.servo_id, p.instruction, p.params) == (7, dx.WRITE, h("40 00 01"))
    p = dx.decode_packet(dx.sync_torque_enable([1, 2, 3], False))
    assert p.servo_id == dx.BROADCAST_ID and p.instruction == dx.SYNC_WRITE
    assert p.params == h("40 00 01 00 01 00 02 00 03 00")


def test_byte_stuffing_documented_rule():
    # e-Manual, Protocol 2.0, "Byte Stuffing": FF FF FD in the payload gets an extra FD
    assert dx.stuff(h("FF FF FD")) == h("FF FF FD FD")
    assert dx.stuff(h("01 FF FF FD 02 FF FF FD")) == h("01 FF FF FD FD 02 FF FF FD FD")
    assert dx.stuff(h("FF FF FF FD")) == h("FF FF FF FD FD")
    assert dx.stuff(h("FF FD FF FD")) == h("FF FD FF FD")
    assert dx.unstuff(h("FF FF FD FD 00")) == h("FF FF FD 00")
    with pytest.raises(FrameError):
        dx.unstuff(h("FF FF FD 00"))
    # a write whose data is FF FF FD: length counts the stuffed bytes, CRC covers them
    packet = dx.write(1, 0x0100, h("FF FF FD"))
    assert packet[7:-2] == h("03 00 01 FF FF FD FD")
    assert int.from_bytes(packet[5:7], "little") == 9
    assert dx.decode_packet(packet).params == h("00 01 FF FF FD")


def test_status_error_byte_decoding():
    names = {1: "result fail", 2: "instruction error", 3: "crc error", 4: "data range error",
             5: "data length error", 6: "data limit error", 7: "access error"}
    for number, name in names.items():
        for alert in (False, True):
            byte = number | (0x80 if alert else 0)
            s = dx.decode_status(dx.status_packet(5, byte))
            assert (s.error_number, s.error_name, s.alert, s.ok) == (number, name, alert, False)
            with pytest.raises(ServoStatusError) as info:
                s.raise_for_error()
            e = info.value
            assert (e.servo_id, e.error_number, e.error_name, e.alert) == (5, number, name, alert)
            assert "id 5" in str(e) and name in str(e)
    # the alert bit alone: a hardware error, the instruction itself succeeded
    s = dx.decode_status(dx.status_packet(3, 0x80))
    assert s.alert and s.error_number == 0 and not s.ok
    with pytest.raises(ServoStatusError, match="hardware alert"):
        s.raise_for_error()
    dx.decode_status(PING_1_STATUS).raise_for_error()  # no error: no exception


def test_encoders_refuse_bad_values():
    with pytest.raises(CommandCheckError):
        dx.sync_write_goal_position({1: 4096})
    with pytest.raises(CommandCheckError):
        dx.sync_write_goal_position({1: -1})
    with pytest.raises(CommandCheckError):
        dx.sync_write_goal_position({1: 100.0})  # a float has skipped calibration
    with pytest.raises(CommandCheckError):
        dx.sync_write_goal_position({1: True})
    with pytest.raises(CommandCheckError):
        dx.sync_write_goal_position({253: 100})
    with pytest.raises(FrameError):
        dx.sync_write_goal_position([(1, 10), (1, 20)])
    with pytest.raises(FrameError):
        dx.sync_write_goal_position({})
    with pytest.raises(CommandCheckError):
        dx.ping(256)
    assert dx.decode_packet(dx.sync_write_goal_position({1: -5000}, limits=(-10000, 10000)))


def test_parser_finds_documented_packets_in_noise_and_chunks():
    stream = (b"\x00\xff\xff" + PING_1_STATUS + b"garbage\xff\xff\xfd" + READ_1_STATUS
              + WRITE_1_STATUS + b"\xff")
    for chunk_size in (1, 2, 3, 7, 1000):
        parser = dx.StatusParser()
        got = []
        for k in range(0, len(stream), chunk_size):
            got += parser.feed(stream[k:k + chunk_size])
        assert [g.servo_id for g in got] == [1, 1, 1]
        assert got[1].u32() == 166
        assert parser.crc_errors == 0


def test_parser_skips_echoed_instruction_packets():
    parser = dx.StatusParser()
    got = parser.feed(PING_1 + PING_1_STATUS + READ_1 + READ_1_STATUS)
    assert [g.params for g in got] == [h("06 04 26"), h("A6 00 00 00")]
    assert parser.skipped == 2


def test_parser_counts_bad_crc_and_recovers():
    bad = bytearray(READ_1_STATUS)
    bad[9] ^= 0x01  # one bit of the data
    parser = dx.StatusParser()
    got = parser.feed(bytes(bad) + WRITE_1_STATUS)
    assert len(got) == 1 and got[0].params == b""
    assert parser.crc_errors == 1
    with pytest.raises(CrcError):
        dx.decode_status(bytes(bad))


def test_parser_recovers_a_packet_hidden_behind_a_corrupt_length():
    # a length flipped to 0x0307 would swallow the next packets; the CRC then fails and
    # the parser rescans from one byte after the bad header
    bad = bytearray(PING_1_STATUS)
    bad[6] = 0x03
    parser = dx.StatusParser()
    got = parser.feed(bytes(bad) + READ_1_STATUS + WRITE_1_STATUS + bytes(800))
    assert [g.params for g in got] == [h("A6 00 00 00"), b""]
    assert parser.crc_errors == 1


def test_parser_rejects_oversized_length_at_once():
    parser = dx.StatusParser(max_length=64)
    huge = dx.HEADER + b"\x01\xff\xff\x55"  # length 65535
    got = parser.feed(huge + WRITE_1_STATUS)
    assert len(got) == 1 and parser.frame_errors == 1
    assert len(parser._buf) < 64


@settings(max_examples=200, deadline=None)
@given(servo_id=st.integers(0, dx.MAX_ID), error=st.integers(0, 255),
       params=st.binary(max_size=64))
def test_status_round_trip(servo_id, error, params):
    packet = dx.status_packet(servo_id, error, params)
    s = dx.decode_status(packet)
    assert (s.servo_id, s.error, s.params) == (servo_id, error, params)
    # the header never appears inside a stuffed packet
    assert packet.find(dx.HEADER, 1) == -1


@settings(max_examples=200, deadline=None)
@given(positions=st.dictionaries(st.integers(0, dx.MAX_ID), st.integers(0, 4095),
                                 min_size=1, max_size=18))
def test_sync_write_round_trip(positions):
    p = dx.decode_packet(dx.sync_write_goal_position(positions))
    assert p.instruction == dx.SYNC_WRITE and p.servo_id == dx.BROADCAST_ID
    assert p.params[:4] == h("74 00 04 00")
    body = p.params[4:]
    decoded = {body[k]: int.from_bytes(body[k + 1:k + 5], "little", signed=True)
               for k in range(0, len(body), 5)}
    assert decoded == positions


@settings(max_examples=200, deadline=None)
@given(data=st.binary(max_size=80))
def test_stuffing_round_trip(data):
    assert dx.unstuff(dx.stuff(data)) == data
    assert b"\xff\xff\xfd\x00" not in dx.stuff(data)


@settings(max_examples=300, deadline=None)
@given(packets=st.lists(st.tuples(st.integers(0, dx.MAX_ID), st.integers(0, 255),
                                  st.binary(max_size=20)), max_size=6),
       noise=st.lists(st.binary(max_size=12), min_size=7, max_size=7),
       seed=st.integers(0, 2**32 - 1))
def test_parser_yields_exactly_the_packets_between_garbage(packets, noise, seed):
    stream = bytearray(noise[0])
    for k, (servo_id, error, params) in enumerate(packets):
        stream += dx.status_packet(servo_id, error, params) + noise[k + 1]
    parser = dx.StatusParser()
    rng = random.Random(seed)
    got = []
    pos = 0
    while pos < len(stream):
        n = rng.randint(1, 16)
        got += parser.feed(bytes(stream[pos:pos + n]))
        pos += n
    got_t = [(g.servo_id, g.error, g.params) for g in got]
    # garbage may by chance contain a valid packet, but every sent packet must be found,
    # in order (a subsequence of the output)
    it = iter(got_t)
    assert all(any(x == p for x in it) for p in packets)


@settings(max_examples=400, deadline=None)
@given(data=st.binary(max_size=300))
def test_parser_never_raises_on_garbage(data):
    parser = dx.StatusParser(max_length=128)
    for k in range(0, len(data), 13):
        parser.feed(data[k:k + 13])
    assert len(parser._buf) <= 128 + 7


@settings(max_examples=300, deadline=None)
@given(index=st.integers(0, 10**6), bit=st.integers(0, 7),
       which=st.sampled_from(DOCUMENTED))
def test_bit_flips_are_caught(index, bit, which):
    bad = bytearray(which)
    bad[index % len(bad)] ^= 1 << bit
    try:
        dx.decode_packet(bytes(bad))
    except ProtocolError:
        pass
    else:  # pragma: no cover - a single bit flip always breaks the CRC-16 or the framing
        pytest.fail("a flipped bit went unnoticed")
    parser = dx.PacketParser()
    assert parser.feed(bytes(bad)) == []


@settings(max_examples=200, deadline=None)
@given(data=st.binary(max_size=40))
def test_decoders_raise_only_protocol_errors(data):
    for decode in (dx.decode_packet, dx.decode_status):
        try:
            decode(data)
        except ProtocolError:
            pass
        try:
            decode(dx.HEADER + data)
        except ProtocolError:
            pass


def test_truncated_packets():
    for packet in DOCUMENTED:
        for n in range(len(packet)):
            with pytest.raises(ProtocolError):
                dx.decode_packet(packet[:n])
            parser = dx.PacketParser()
            assert parser.feed(packet[:n]) == []
            assert len(parser.feed(packet[n:])) == 1  # the rest completes it
