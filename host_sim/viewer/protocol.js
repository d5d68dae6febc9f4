// The board's output protocol decoded in the page (docs/protocol.md): binary COBS frames with a
// CRC-16/CCITT-FALSE, and text lines. A line-by-line port of the host decoders
// (host_sim/lib/frame_decoder.cpp, text_decoder.cpp, decode_types.cpp) so that the page and
// `imu-sim decode` give the same rows and the same counters for the same bytes; the browser
// tests (tests/browser/) check that on streams made by the C++ encoder, corrupted ones included.
// No DOM here: the module runs in the page and under node alike.
//
// Integers: the wire's sequence and time are uint32 and wrap, so every difference is taken
// modulo 2^32 with `>>> 0`; unwrapped times stay below 2^53 and are exact in a double.

const kProtocolVersion = 1;
const kFrameTypeSample = 1;
const kFrameTypeMessage = 2;
const kFrameTypeSampleValues = 3; // the sample with the sensor values (`raw on`)
const kSampleValuesPayloadSize = 54;
const kQ24One = 16777216; // 2^24
const kSamplePayloadSize = 28;
const kCrcSize = 2;
const kMaxDecodedFrame = 1 + 200 + kCrcSize; // the longest message frame
const kMaxSegment = kMaxDecodedFrame + Math.floor(kMaxDecodedFrame / 254) + 1; // COBS-encoded
const kMinEncoded = 4; // a COBS code byte, the header and the CRC
const kQ30One = 1073741824; // 2^30
const kQuatOutOfRange = 0x20;
const kBinaryNormTolerance = 1e-4;
const kHalfRange = 0x80000000;
const kSlackUs = 2000000;
export const kMaxTextLineBytes = 256;

/** The status flag bits (docs/protocol.md, "Status flags"), lowest bit first. */
export const kFlagNames = [
    "calibrating",
    "sensor error",
    "samples missed",
    "accel ignored",
    "startup",
    "quat out of range",
];

/** The counters `imu-sim decode` prints, zeroed. */
export function newStats() {
    return {
        frames: 0,
        crc_errors: 0,
        malformed: 0,
        garbage_bytes: 0,
        gaps: 0,
        frames_lost: 0,
        restarts: 0,
        time_jumps: 0,
        invalid: 0,
        messages: 0,
        first_problem: "",
    };
}

function noteProblem(stats, offset, what) {
    if (stats.first_problem === "") {
        stats.first_problem = `byte ${offset}: ${what}`;
    }
}

const kCrcTable = (() => {
    const table = new Uint16Array(256);
    for (let i = 0; i < 256; ++i) {
        let c = i << 8;
        for (let k = 0; k < 8; ++k) {
            c = c & 0x8000 ? ((c << 1) ^ 0x1021) & 0xffff : (c << 1) & 0xffff;
        }
        table[i] = c;
    }
    return table;
})();

/** CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection) of bytes[0..n). */
export function crc16(bytes, n) {
    let crc = 0xffff;
    for (let i = 0; i < n; ++i) {
        crc = ((crc << 8) & 0xffff) ^ kCrcTable[(crc >>> 8) ^ bytes[i]];
    }
    return crc;
}

/**
 * COBS-decodes input[start, start + n) into out (as protocol::cobs_decode): the decoded length,
 * or -1 for an empty input, a zero byte, a code running past the end, or too little room.
 */
export function cobsDecode(input, start, n, out) {
    if (n === 0) {
        return -1;
    }
    const end = start + n;
    let r = start;
    let w = 0;
    while (r < end) {
        const code = input[r++];
        if (code === 0) {
            return -1;
        }
        const dataBytes = code - 1;
        if (dataBytes > end - r) {
            return -1;
        }
        for (let k = 0; k < dataBytes; ++k) {
            const b = input[r++];
            if (b === 0 || w === out.length) {
                return -1;
            }
            out[w++] = b;
        }
        if (code !== 0xff && r < end) {
            if (w === out.length) {
                return -1;
            }
            out[w++] = 0;
        }
    }
    return w;
}

/** Device text made printable as the host does (io::printable): other bytes become \xNN. */
export function printable(bytes) {
    let out = "";
    for (const u of bytes) {
        if ((u >= 0x20 && u < 0x7f) || u === 0x09) {
            out += String.fromCharCode(u);
        } else {
            out += "\\x" + u.toString(16).toUpperCase().padStart(2, "0");
        }
    }
    return out;
}

/** Why a quaternion breaks the protocol's promise, or null (check_unit_quaternion). */
function checkUnitQuaternion(sample, componentsInRange, tolerance) {
    if (!componentsInRange) {
        return "a quaternion component beyond +-1 (the protocol promises |q30| <= 2^30)";
    }
    if ((sample.flags & kQuatOutOfRange) !== 0) {
        return "a sample the device flagged as out of range (its filter state was not finite)";
    }
    const q = sample.q;
    const sum = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    if (!(Math.abs(Math.sqrt(sum) - 1.0) <= tolerance)) {
        return "a quaternion whose norm is not 1 (the protocol sends unit quaternions)";
    }
    return null;
}

/**
 * One time line for the samples (SampleTimeline in decode_types.hpp): sequence gaps and
 * restarts, the 32-bit time unwrapped, and a sample whose time follows neither neighbour held
 * back and dropped, so that one bad time never shifts the samples after it.
 */
export class SampleTimeline {
    constructor() {
        this.haveLast = false;
        this.lastSequence = 0;
        this.lastWireUs = 0;
        this.lastUnwrappedUs = 0;
        this.periodUs = 0; // mean time per sequence step; 0 = not known yet
        this.held = null;
    }

    plausible(advance, forwardUs) {
        if (forwardUs >= kHalfRange) {
            return false; // the time went back
        }
        return this.periodUs === 0 || forwardUs <= 8 * advance * this.periodUs + kSlackUs;
    }

    dropHeld(stats) {
        if (this.held !== null) {
            ++stats.invalid;
            noteProblem(
                stats,
                this.held.offset,
                "a sample time that follows neither neighbour (dropped: damaged or colliding frame)",
            );
            this.held = null;
        }
    }

    accept(sample, wireUs, advance, unwrappedUs, stats, emit) {
        if (this.haveLast && advance > 1) {
            ++stats.gaps;
            stats.frames_lost += advance - 1;
        }
        if (this.haveLast && advance > 0 && unwrappedUs > this.lastUnwrappedUs) {
            const step = Math.floor((unwrappedUs - this.lastUnwrappedUs) / advance);
            this.periodUs =
                this.periodUs === 0 ? step : Math.floor((7 * this.periodUs + step) / 8);
        }
        this.haveLast = true;
        this.lastSequence = sample.sequence;
        this.lastWireUs = wireUs;
        this.lastUnwrappedUs = unwrappedUs;
        sample.time_us = unwrappedUs;
        ++stats.frames;
        emit(sample);
    }

    add(sample, wireUs, offset, stats, emit) {
        if (!this.haveLast) {
            this.accept(sample, wireUs, 0, wireUs, stats, emit);
            return;
        }
        const advance = (sample.sequence - this.lastSequence) >>> 0;
        if (advance === 0 || advance >= kHalfRange) {
            // The sequence went back or repeated: the device restarted, and so does its clock.
            this.dropHeld(stats);
            ++stats.restarts;
            this.periodUs = 0;
            this.haveLast = false;
            this.accept(sample, wireUs, 0, wireUs, stats, emit);
            return;
        }
        const forward = (wireUs - this.lastWireUs) >>> 0;
        if (this.plausible(advance, forward)) {
            this.dropHeld(stats);
            this.accept(sample, wireUs, advance, this.lastUnwrappedUs + forward, stats, emit);
            return;
        }
        if (this.held !== null) {
            const h = this.held;
            const advanceFromHeld = (sample.sequence - h.sample.sequence) >>> 0;
            const forwardFromHeld = (wireUs - h.wireUs) >>> 0;
            if (
                advanceFromHeld !== 0 &&
                advanceFromHeld < kHalfRange &&
                this.plausible(advanceFromHeld, forwardFromHeld)
            ) {
                // Two samples agree: the device time really jumped at the held one.
                this.held = null;
                ++stats.time_jumps;
                const jump = (h.wireUs - this.lastWireUs) >>> 0;
                const heldUnwrapped = jump < kHalfRange ? this.lastUnwrappedUs + jump : h.wireUs;
                const savedPeriod = this.periodUs;
                const heldAdvance = (h.sample.sequence - this.lastSequence) >>> 0;
                this.accept(h.sample, h.wireUs, heldAdvance, heldUnwrapped, stats, emit);
                this.periodUs = savedPeriod; // a jump is not a step of the output rate
                this.accept(
                    sample,
                    wireUs,
                    advanceFromHeld,
                    heldUnwrapped + forwardFromHeld,
                    stats,
                    emit,
                );
                return;
            }
            this.dropHeld(stats);
        }
        this.held = { sample, wireUs, offset };
    }

    finish(stats) {
        this.dropHeld(stats);
    }
}

function loadLe32(p, i) {
    return (p[i] | (p[i + 1] << 8) | (p[i + 2] << 16) | (p[i + 3] << 24)) >>> 0;
}

/** True when the COBS code bytes from `start` lead exactly to `end`: a frame could start here. */
function cobsChainEndsAt(bytes, start, end) {
    let i = start;
    while (i < end) {
        if (bytes[i] === 0) {
            return false;
        }
        i += bytes[i];
    }
    return i === end;
}

/**
 * Binary mode: bytes in chunks of any size, split on 0x00, COBS-decoded and checked; valid
 * samples go to sinks.sample({sequence, time_us, q: [w, x, y, z], flags}) and message frames to
 * sinks.message(text). Memory is bounded whatever the input.
 */
export class BinaryDecoder {
    constructor(sinks) {
        this.sinks = sinks;
        this.stats = newStats();
        this.timeline = new SampleTimeline();
        this.segment = new Uint8Array(2 * kMaxSegment);
        this.kept = 0; // bytes of this segment kept in `segment` (at most 2 kMaxSegment)
        this.segmentBytes = 0; // bytes in this segment
        this.decoded = new Uint8Array(kMaxDecodedFrame);
        this.offset = 0; // bytes fed so far
        this.segmentStart = 0;
        this.synced = false; // a 0x00 has been seen
        this.emit = (s) => this.sinks.sample && this.sinks.sample(s);
    }

    /** data: a Uint8Array. */
    feed(data) {
        const n = data.length;
        let i = 0;
        while (i < n) {
            const zero = data.indexOf(0, i);
            const stop = zero < 0 ? n : zero;
            this.append(data, i, stop - i);
            this.offset += stop - i;
            if (zero < 0) {
                return;
            }
            this.segmentDone(!this.synced);
            this.synced = true;
            this.segmentStart = this.offset + 1;
            ++this.offset;
            i = stop + 1;
        }
    }

    /** End of input: decodes or discards an unterminated last segment. */
    finish() {
        this.segmentDone(true);
        this.timeline.finish(this.stats);
    }

    append(data, from, n) {
        while (n > 0) {
            if (this.kept === 2 * kMaxSegment) {
                // Too long for any frame: keep only the tail any frame could still end in.
                this.segment.copyWithin(0, kMaxSegment, 2 * kMaxSegment);
                this.kept = kMaxSegment;
            }
            const take = Math.min(n, 2 * kMaxSegment - this.kept);
            this.segment.set(data.subarray(from, from + take), this.kept);
            this.kept += take;
            this.segmentBytes += take;
            from += take;
            n -= take;
        }
    }

    segmentDone(lenient) {
        const n = this.segmentBytes;
        this.segmentBytes = 0;
        if (n === 0) {
            return; // back-to-back delimiters: idle fill, not garbage
        }
        const crc = { error: false };
        let problem = "segment longer than any frame";
        if (n <= kMaxSegment) {
            problem = this.tryFrame(0, n, crc);
        }
        if (problem !== null) {
            // Junk glued in front of a good frame (noise, boot text, a switch from text mode):
            // the longest tail that is a whole COBS chain and a valid frame is that frame.
            const size = this.kept;
            const first = size > kMaxSegment ? size - kMaxSegment : 1;
            for (let p = first; p + kMinEncoded <= size; ++p) {
                const tailCrc = { error: false };
                if (
                    cobsChainEndsAt(this.segment, p, size) &&
                    this.tryFrame(p, size - p, tailCrc) === null
                ) {
                    this.stats.garbage_bytes += n - (size - p);
                    this.kept = 0;
                    return;
                }
            }
        }
        this.kept = 0;
        if (problem === null) {
            return;
        }
        this.stats.garbage_bytes += n;
        if (!lenient) {
            if (crc.error) {
                ++this.stats.crc_errors;
            } else {
                ++this.stats.malformed;
            }
            noteProblem(this.stats, this.segmentStart, problem);
        }
    }

    tryFrame(start, size, crc) {
        const d = this.decoded;
        const n = cobsDecode(this.segment, start, size, d);
        if (n < 0) {
            return "invalid COBS encoding";
        }
        if (n < 1 + kCrcSize) {
            return "frame too short";
        }
        if (crc16(d, n) !== 0) {
            // zero residue: the CRC is sent MSB first
            crc.error = true;
            return "CRC mismatch";
        }
        const header = d[0];
        if (header >> 4 !== kProtocolVersion) {
            return "unsupported protocol version";
        }
        const type = header & 0x0f;
        if (type === kFrameTypeMessage) {
            ++this.stats.messages;
            if (this.sinks.message) {
                this.sinks.message(printable(d.subarray(1, n - 2)));
            }
            return null;
        }
        if (type !== kFrameTypeSample && type !== kFrameTypeSampleValues) {
            return "unknown frame type";
        }
        const withValues = type === kFrameTypeSampleValues;
        if (n !== (withValues ? kSampleValuesPayloadSize : kSamplePayloadSize)) {
            return "sample frame of wrong length";
        }
        const sequence = loadLe32(d, 1);
        const timeUs = loadLe32(d, 5);
        const q = [0, 0, 0, 0];
        let inRange = true;
        for (let i = 0; i < 4; ++i) {
            const q30 = loadLe32(d, 9 + 4 * i) | 0;
            inRange = inRange && q30 >= -kQ30One && q30 <= kQ30One;
            q[i] = q30 / kQ30One;
        }
        const sample = { sequence, time_us: 0, q, flags: d[25] };
        if (withValues) {
            const v = (at) => (loadLe32(d, at) | 0) / kQ24One;
            const t = d[50] | (d[51] << 8);
            sample.values = {
                gyro_rad_s: [v(26), v(30), v(34)],
                accel_g: [v(38), v(42), v(46)],
                temp_c: (t < 0x8000 ? t : t - 0x10000) / 100,
            };
        }
        const why = checkUnitQuaternion(sample, inRange, kBinaryNormTolerance);
        if (why !== null) {
            ++this.stats.invalid;
            noteProblem(this.stats, this.segmentStart, why);
            return null;
        }
        this.timeline.add(sample, timeUs, this.segmentStart, this.stats, this.emit);
        return null;
    }
}

/** Decimal integer of at most 10 digits, <= max; null otherwise (parse_u32). */
function parseU32(s, max) {
    if (s.length === 0 || s.length > 10) {
        return null;
    }
    let v = 0;
    for (let i = 0; i < s.length; ++i) {
        const c = s.charCodeAt(i);
        if (c < 48 || c > 57) {
            return null;
        }
        v = v * 10 + (c - 48);
    }
    return v > max ? null : v;
}

/**
 * "-?digits.digits" (at most 15 digits) -> {value, decimals} or null (parse_decimal): the value
 * is m / 10^d with both exact doubles, one correctly rounded division, as the host computes it.
 */
function parseDecimal(s) {
    const negative = s.length > 0 && s[0] === "-";
    let i = negative ? 1 : 0;
    let m = 0;
    let digits = 0;
    const intStart = i;
    for (; i < s.length && s[i] >= "0" && s[i] <= "9"; ++i, ++digits) {
        m = m * 10 + (s.charCodeAt(i) - 48);
    }
    if (i === intStart || i >= s.length || s[i] !== ".") {
        return null;
    }
    const fracStart = ++i;
    for (; i < s.length && s[i] >= "0" && s[i] <= "9"; ++i, ++digits) {
        m = m * 10 + (s.charCodeAt(i) - 48);
    }
    if (i !== s.length || i === fracStart || digits > 15) {
        return null;
    }
    const decimals = i - fracStart;
    let scale = 1.0;
    for (let k = 0; k < decimals; ++k) {
        scale *= 10.0;
    }
    const value = m / scale;
    return { value: negative ? -value : value, decimals };
}

function parseAngle(s) {
    if (s === "nan" || parseDecimal(s) !== null) {
        return true;
    }
    return parseU32(s.length > 0 && s[0] === "-" ? s.substring(1) : s, 0xffffffff) !== null;
}

/**
 * Text mode: `seq,t_us,qw,qx,qy,qz[,e1,e2,e3],flags` lines ending in LF (a CR before it is
 * dropped); `#` lines are device messages. Same sinks as BinaryDecoder.
 */
export class TextDecoder {
    constructor(sinks) {
        this.sinks = sinks;
        this.stats = newStats();
        this.timeline = new SampleTimeline();
        this.line = new Uint8Array(kMaxTextLineBytes);
        this.lineBytes = 0;
        this.offset = 0;
        this.lineStart = 0;
        this.synced = false;
        this.crLast = false;
        this.emit = (s) => this.sinks.sample && this.sinks.sample(s);
    }

    feed(data) {
        for (let i = 0; i < data.length; ++i, ++this.offset) {
            const c = data[i];
            if (c === 0x0a || c === 0x00) {
                // 0x00 never occurs in text but ends every binary frame: what comes before it is
                // used if whole, else garbage, and a switch from binary to text resyncs at once.
                this.lineDone(c === 0x00 || !this.synced);
                this.synced = true;
                this.lineStart = this.offset + 1;
                continue;
            }
            if (this.lineBytes < kMaxTextLineBytes) {
                this.line[this.lineBytes] = c;
            }
            ++this.lineBytes;
            this.crLast = c === 0x0d;
        }
    }

    finish() {
        this.lineDone(true);
        this.timeline.finish(this.stats);
    }

    /** Why the line (kept bytes [0, n)) is not a sample, or the sample. */
    parse(n) {
        let text = "";
        for (let i = 0; i < n; ++i) {
            const u = this.line[i];
            if (u < 0x20 || u > 0x7e) {
                return { problem: "control or non-ASCII byte in text line" };
            }
            text += String.fromCharCode(u);
        }
        const fields = text.split(",");
        const count = fields.length;
        if (count !== 7 && count !== 10 && count !== 14 && count !== 17) {
            return { problem: "text line without 7, 10, 14 or 17 fields" };
        }
        // 14 and 17: the sensor values after the flags (gyro rad/s, accel g, degC).
        const withValues = count >= 14;
        const flagsAt = withValues ? count - 8 : count - 1;
        const sequence = parseU32(fields[0], 0xffffffff);
        if (sequence === null) {
            return { problem: "bad sequence number" };
        }
        const timeUs = parseU32(fields[1], 0xffffffff);
        if (timeUs === null) {
            return { problem: "bad time_us" };
        }
        const q = [0, 0, 0, 0];
        let decimals = 0;
        for (let i = 0; i < 4; ++i) {
            const d = parseDecimal(fields[2 + i]);
            if (d === null) {
                return { problem: "bad quaternion component" };
            }
            if (i > 0 && d.decimals !== decimals) {
                return { problem: "quaternion components with different decimals (dropped digit?)" };
            }
            q[i] = d.value;
            decimals = d.decimals;
        }
        if (flagsAt === 9) {
            for (let i = 6; i < 9; ++i) {
                if (!parseAngle(fields[i])) {
                    return { problem: "bad Euler angle" };
                }
            }
        }
        const flags = parseU32(fields[flagsAt], 255);
        if (flags === null) {
            return { problem: "bad flags" };
        }
        const sample = { sequence, time_us: 0, q, flags };
        if (withValues) {
            const v = [];
            for (let i = 0; i < 7; ++i) {
                const d = parseDecimal(fields[flagsAt + 1 + i]);
                if (d === null) {
                    return { problem: "bad sensor value" };
                }
                v.push(d.value);
            }
            sample.values = { gyro_rad_s: v.slice(0, 3), accel_g: v.slice(3, 6), temp_c: v[6] };
        }
        return { problem: null, sample, timeUs, decimals };
    }

    lineDone(lenient) {
        if (this.crLast) {
            // CRLF: the CR is part of the terminator
            --this.lineBytes;
            this.crLast = false;
        }
        const bytes = this.lineBytes;
        let problem = null;
        if (bytes === 0) {
            // empty line: nothing
        } else if (bytes > kMaxTextLineBytes) {
            problem = "text line too long";
        } else if (this.line[0] === 0x23) {
            ++this.stats.messages;
            if (this.sinks.message) {
                const skip = bytes > 1 && this.line[1] === 0x20 ? 2 : 1;
                this.sinks.message(printable(this.line.subarray(skip, bytes)));
            }
        } else {
            const r = this.parse(bytes);
            problem = r.problem;
            if (problem === null) {
                // Each component is within half a unit of its last decimal: |q| within 10^-d of 1.
                let tolerance = 1.0;
                for (let k = 0; k < r.decimals; ++k) {
                    tolerance /= 10.0;
                }
                tolerance += 1e-6;
                const q = r.sample.q;
                const inRange =
                    Math.abs(q[0]) <= 1 &&
                    Math.abs(q[1]) <= 1 &&
                    Math.abs(q[2]) <= 1 &&
                    Math.abs(q[3]) <= 1;
                const why = checkUnitQuaternion(r.sample, inRange, tolerance);
                if (why !== null) {
                    ++this.stats.invalid;
                    noteProblem(this.stats, this.lineStart, why);
                } else {
                    this.timeline.add(r.sample, r.timeUs, this.lineStart, this.stats, this.emit);
                }
            }
        }
        if (problem !== null) {
            this.stats.garbage_bytes += bytes;
            if (!lenient) {
                ++this.stats.malformed;
                noteProblem(this.stats, this.lineStart, problem);
            }
        }
        this.lineBytes = 0;
    }
}

/** A decoder for "binary" or "text". */
export function makeDecoder(mode, sinks) {
    return mode === "text" ? new TextDecoder(sinks) : new BinaryDecoder(sinks);
}

/** A recorded capture's mode: binary frames hold 0x00 delimiters, text never does. */
export function detectMode(bytes) {
    return bytes.indexOf(0) >= 0 ? "binary" : "text";
}

/** Decodes a whole capture: {rows: [{sequence, t_s, q, flags}], messages, stats}. */
export function decodeAll(bytes, mode) {
    const rows = [];
    const messages = [];
    const decoder = makeDecoder(mode, {
        sample: (s) =>
            rows.push({
                sequence: s.sequence,
                t_s: s.time_us / 1e6,
                q: s.q,
                flags: s.flags,
                values: s.values,
            }),
        message: (m) => messages.push(m),
    });
    decoder.feed(bytes);
    decoder.finish();
    return { rows, messages, stats: decoder.stats };
}
