// Angles from the board's quaternion and the comparison with a truth file. No DOM.
// Quaternions are scalar first, [w, x, y, z], sensor -> earth (fusion/quaternion.hpp).

const kDeg = 180 / Math.PI;

/** Roll, pitch, yaw in degrees: the ZYX intrinsic sequence (yaw about z first), as `euler ZYX`. */
export function eulerZyxDeg(q) {
    const [w, x, y, z] = q;
    const roll = Math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
    const pitch = Math.asin(Math.max(-1, Math.min(1, 2 * (w * y - z * x))));
    const yaw = Math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
    return { roll: roll * kDeg, pitch: pitch * kDeg, yaw: yaw * kDeg };
}

/**
 * Inclination error in degrees between an estimate and the truth: the tilt part of
 * d = e * r^-1, 2 acos(sqrt(dw^2 + dz^2)) (imu_sim::inclination_error_deg, host_sim/lib/eval.cpp).
 */
export function inclinationErrorDeg(e, r) {
    const ne = Math.hypot(e[0], e[1], e[2], e[3]);
    const nr = Math.hypot(r[0], r[1], r[2], r[3]);
    if (!(ne > 0) || !(nr > 0) || !isFinite(ne) || !isFinite(nr)) {
        return NaN;
    }
    const [aw, ax, ay, az] = e.map((v) => v / ne);
    const [bw, bx, by, bz] = [r[0] / nr, -r[1] / nr, -r[2] / nr, -r[3] / nr];
    const dw = aw * bw - ax * bx - ay * by - az * bz;
    const dz = aw * bz + ax * by - ay * bx + az * bw;
    const c = Math.sqrt(dw * dw + dz * dz);
    return 2 * Math.acos(Math.min(c, 1)) * kDeg;
}

/**
 * A truth CSV as imu-sim writes and reads it (`gen --truth`, or a tests/data/broad sample CSV):
 * `#` lines, a header naming t_s, qw, qx, qy, qz among other columns, then rows. Rows whose
 * quaternion is not finite (BROAD marks missing optical truth with nan) are skipped.
 * Returns {t: Float64Array, q: [[w, x, y, z]...], t_first: the first row's time, skipped or
 * not} or throws with the line that is wrong.
 */
export function parseTruthCsv(text) {
    const lines = text.split("\n");
    let header = null;
    const t = [];
    const q = [];
    let tFirst = NaN;
    for (let i = 0; i < lines.length; ++i) {
        const line = lines[i].trim();
        if (line === "" || line.startsWith("#")) {
            continue;
        }
        const fields = line.split(",");
        if (header === null) {
            const col = (name) => fields.indexOf(name);
            header = ["t_s", "qw", "qx", "qy", "qz"].map(col);
            if (header.some((k) => k < 0)) {
                throw new Error(`line ${i + 1}: expected a header with t_s,qw,qx,qy,qz`);
            }
            continue;
        }
        const v = header.map((k) => Number(fields[k]));
        if (!isFinite(v[0])) {
            throw new Error(`line ${i + 1}: expected a number for t_s, found '${fields[header[0]]}'`);
        }
        if (isNaN(tFirst)) {
            tFirst = v[0];
        }
        if (v.slice(1).every(isFinite)) {
            t.push(v[0]);
            q.push(v.slice(1));
        }
    }
    if (t.length === 0) {
        throw new Error("no row with a finite truth quaternion");
    }
    return { t: Float64Array.from(t), q, t_first: tFirst };
}

/** The truth row nearest time `t_s`, or -1 when none is within `tolerance_s`. */
export function nearestTruth(truth, t_s, tolerance_s) {
    const t = truth.t;
    let lo = 0;
    let hi = t.length - 1;
    while (lo < hi) {
        const mid = (lo + hi) >> 1;
        if (t[mid] < t_s) {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    let best = lo;
    if (lo > 0 && Math.abs(t[lo - 1] - t_s) < Math.abs(t[lo] - t_s)) {
        best = lo - 1;
    }
    return Math.abs(t[best] - t_s) <= tolerance_s ? best : -1;
}
