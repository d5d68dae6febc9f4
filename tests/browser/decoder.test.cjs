// The page's decoder (host_sim/viewer/protocol.js) against `imu-sim decode` on streams the C++
// encoder makes at test time (`imu-sim replay --uart-out`), clean and damaged, in both modes,
// and on the hand-made golden streams of tests/data/protocol: the same rows (bit for bit: the
// CSV's 17 significant digits give the double back) and every counter the same.
"use strict";
const fs = require("node:fs");
const path = require("node:path");
const { pathToFileURL } = require("node:url");
const c = require("./common.cjs");

function compare(name, js, host) {
    for (const key of Object.keys(host.stats)) {
        c.check(
            js.stats[key] === host.stats[key],
            `${name}: ${key} is ${JSON.stringify(js.stats[key])} in the page's decoder, ` +
                `${JSON.stringify(host.stats[key])} in imu-sim decode\n${host.summary}`,
        );
    }
    c.check(
        js.rows.length === host.rows.length,
        `${name}: ${js.rows.length} rows, imu-sim decode gives ${host.rows.length}`,
    );
    for (let i = 0; i < host.rows.length; ++i) {
        const a = js.rows[i];
        const b = host.rows[i];
        const same =
            a.t_s.toFixed(6) === b.t_s.toFixed(6) && a.q.every((v, k) => v === b.q[k]);
        c.check(same, `${name}: row ${i}: ${JSON.stringify(a)} vs ${JSON.stringify(b)}`);
    }
}

c.main(async () => {
    const protocol = await import(pathToFileURL(path.join(c.env("VIEWER_DIR"), "protocol.js")));
    const work = c.workDir();
    const data = c.env("TEST_DATA_DIR");
    const source = path.join(data, "e2e", "broad_02_first70s.csv.gz");
    const streams = [];
    for (const mode of ["binary", "text"]) {
        const clean = c.replayToUart(source, mode, path.join(work, `broad02.${mode}`));
        streams.push({ name: `${mode} clean`, mode, bytes: clean });
        const damage = [
            { flips: 40 },
            { flips: 400, seed: 7 },
            { drops: 60, inserts: 60 },
            { flips: 200, drops: 100, inserts: 300 },
        ];
        damage.forEach((d, k) => {
            const seed = d.seed || 1000 + k;
            streams.push({
                name: `${mode} damaged ${JSON.stringify(d)} seed ${seed}`,
                mode,
                bytes: c.corrupt(clean, seed, d),
            });
        });
        // A device reset (the sequence starts again) and a long run of line noise.
        streams.push({
            name: `${mode} restart`,
            mode,
            bytes: Buffer.concat([clean.subarray(0, 150007), clean.subarray(0, 90000)]),
        });
        const noise = Buffer.from(Array.from({ length: 1000 }, (_, i) => 1 + ((i * 37) % 250)));
        streams.push({
            name: `${mode} 1000 bytes of noise`,
            mode,
            bytes: Buffer.concat([clean.subarray(0, 30000), noise, clean.subarray(30000, 60000)]),
        });
    }
    // The sensor-values output (`raw on`: frame type 3, the value columns), clean and damaged.
    for (const mode of ["binary", "text"]) {
        const raw = c.replayToUart(source, mode, path.join(work, `broad02_raw.${mode}`), ["--raw"]);
        streams.push({ name: `${mode} with sensor values`, mode, bytes: raw, values: true });
        streams.push({
            name: `${mode} with sensor values, damaged`,
            mode,
            bytes: c.corrupt(raw, 2000, { flips: 100, drops: 20, inserts: 20 }),
            values: true,
        });
    }
    streams.push({
        name: "golden stream_binary.bin",
        mode: "binary",
        bytes: fs.readFileSync(path.join(data, "protocol", "stream_binary.bin")),
    });
    streams.push({
        name: "golden stream_text.txt",
        mode: "text",
        bytes: fs.readFileSync(path.join(data, "protocol", "stream_text.txt")),
    });
    let crcSeen = 0;
    for (const [k, s] of streams.entries()) {
        const file = path.join(work, `stream_${k}.${s.mode}`);
        fs.writeFileSync(file, s.bytes);
        const host = c.imuSimDecode(file, s.mode);
        const js = protocol.decodeAll(new Uint8Array(s.bytes), s.mode);
        compare(s.name, js, host);
        if (s.values) {
            c.check(
                js.rows.length > 0 && js.rows.every((r) => r.values && r.values.accel_g.length === 3),
                `${s.name}: rows without the sensor values`,
            );
        }
        crcSeen += js.stats.crc_errors;
        console.log(
            `${s.name}: ${js.rows.length} rows, crc errors ${js.stats.crc_errors}, ` +
                `malformed ${js.stats.malformed}, invalid ${js.stats.invalid}: same as imu-sim decode`,
        );
    }
    c.check(crcSeen > 0, "no stream had a CRC error: the damage did not reach the decoder");
});
