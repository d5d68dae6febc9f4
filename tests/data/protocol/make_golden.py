#!/usr/bin/env python3
"""Writes the golden protocol files in this folder from docs/protocol.md, independently of the
C++ encoder (Python's binascii.crc_hqx is CRC-16/CCITT with a given init; COBS as in Cheshire &
Baker 1999). Run: python3 make_golden.py   (deterministic; no inputs)."""
import binascii
import math
import struct

def crc16(data):
    return binascii.crc_hqx(data, 0xFFFF)  # poly 0x1021, no reflection: CRC-16/CCITT-FALSE

def cobs(data):
    out, block = bytearray(), bytearray()
    for i, b in enumerate(data):
        if b == 0:
            out += bytes([len(block) + 1]) + block
            block = bytearray()
        else:
            block.append(b)
            if len(block) == 254 and i + 1 < len(data):
                out += b'\xff' + block
                block = bytearray()
    out += bytes([len(block) + 1]) + block
    return bytes(out)

def sample_payload(seq, t_us, q30, flags):
    p = bytes([0x11]) + struct.pack('<II4iB', seq, t_us, *q30, flags)
    return p + struct.pack('>H', crc16(p))

def message_payload(text):
    p = bytes([0x12]) + text.encode('ascii')
    return p + struct.pack('>H', crc16(p))

def frame(payload):
    return cobs(payload) + b'\x00'

def q30(x):
    return max(-(1 << 30), min(1 << 30, int(round(x * (1 << 30)))))

def fmt7(v):
    s = '%.7f' % (v / float(1 << 30))
    return s[1:] if s.startswith('-') and float(s) == 0.0 else s

# --- single frames (byte-exact golden tests) ---
open('sample_identity.bin', 'wb').write(frame(sample_payload(1, 1000, (1 << 30, 0, 0, 0), 0)))
open('sample_mixed.bin', 'wb').write(
    frame(sample_payload(0x12345678, 0x89ABCDEF, (1 << 29, -(1 << 29), 1, -(1 << 30)), 0x05)))
open('message_ok.bin', 'wb').write(frame(message_payload('ok')))

# --- a stream for the decoder: 10 samples at 100 Hz, rotation about z by 10 deg per sample;
# sequence and time both wrap; sample 3 corrupted (CRC error), sample 6 lost, garbage around.
SEQ0 = 0xFFFFFFFC
T0 = (1 << 32) - 30000
samples = []
for k in range(10):
    a = math.radians(10.0 * k)
    q = (q30(math.cos(a / 2)), 0, 0, q30(math.sin(a / 2)))
    # flags: start-up on the first two, samples missed on the one after the lost sample 6
    flags = 0x10 if k < 2 else 0x04 if k == 7 else 0
    samples.append(((SEQ0 + k) & 0xFFFFFFFF, (T0 + 10000 * k) & 0xFFFFFFFF, q, flags))

# Leading junk glued to the first frame (no 0x00 between): the decoder must still find sample 0.
binary = bytearray(b'\x55\xaa\x13\x37\x42')
csv_binary = ['t_s,qw,qx,qy,qz,seq,flags']
for k, (seq, t, q, flags) in enumerate(samples):
    if k == 6:
        continue  # lost on the wire
    f = bytearray(frame(sample_payload(seq, t, q, flags)))
    if k == 3:
        f[12] ^= 0x10  # a flipped bit inside the quaternion: CRC error (byte stays non-zero)
        assert f[12] != 0
    binary += f
    if k == 7:
        binary += b'garbage\x00'  # a malformed segment: 'g' promises 102 bytes (COBS truncated)
    if k == 8:
        binary += frame(message_payload('cal done'))
    if k != 3:
        t_unwrapped = T0 + 10000 * k
        csv_binary.append('%.6f,%s,%d,%d' % (t_unwrapped / 1e6,
                                             ','.join('%.17g' % (c / float(1 << 30)) for c in q),
                                             seq, flags))
open('stream_binary.bin', 'wb').write(bytes(binary))
open('stream_binary_expected.csv', 'w').write('\n'.join(csv_binary) + '\n')

# --- the same samples as text lines with Euler angles (zyx, degrees, 2 decimals) ---
text = 'x7\x01garbage\r\n# seq,t_us,qw,qx,qy,qz,z_deg,y_deg,x_deg,flags\r\n'
csv_text = ['t_s,qw,qx,qy,qz,seq,flags']
for k, (seq, t, q, flags) in enumerate(samples):
    if k == 6:
        continue
    fields = [str(seq), str(t)] + [fmt7(c) for c in q] + ['%.2f' % (10.0 * k), '0.00', '0.00',
                                                           str(flags)]
    if k == 3:
        fields[3] = fields[3][:-1]  # a dropped character: qx has 6 decimals -> malformed
    text += ','.join(fields) + '\r\n'
    if k == 8:
        text += '# cal done\r\n'
    if k != 3:
        t_unwrapped = T0 + 10000 * k
        csv_text.append('%.6f,%s,%d,%d' % (t_unwrapped / 1e6,
                                           ','.join('%.17g' % float(fmt7(c)) for c in q),
                                           seq, flags))
open('stream_text.txt', 'w', newline='').write(text)
open('stream_text_expected.csv', 'w').write('\n'.join(csv_text) + '\n')
