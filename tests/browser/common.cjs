// Shared pieces of the browser tests: running imu-sim, reading what `imu-sim decode` wrote and
// printed, corrupting a stream with a seeded generator, and launching Debian's chromium.
"use strict";
const { execFileSync, spawnSync } = require("node:child_process");
const fs = require("node:fs");
const path = require("node:path");

/** Environment the CMake registration passes; every one is required. */
function env(name) {
    const v = process.env[name];
    if (!v) {
        throw new Error(`${name} is not set (the tests are run by ctest: tests/browser)`);
    }
    return v;
}

const imuSim = () => env("IMU_SIM");
const workDir = () => {
    const d = env("WORK_DIR");
    fs.mkdirSync(d, { recursive: true });
    return d;
};

/** `imu-sim replay SOURCE --mode MODE --uart-out OUT`: the C++ encoder's bytes. */
function replayToUart(source, mode, out, extra = []) {
    const est = out + ".estimate.csv";
    const args = ["replay", source, "-o", est, "--mode", mode, "--uart-out", out, ...extra];
    execFileSync(imuSim(), args, {
        stdio: ["ignore", "ignore", "pipe"],
    });
    return fs.readFileSync(out);
}

/** The counters of a decode summary, by the names protocol.js's newStats() uses. */
function parseSummary(text) {
    const grab = (re) => {
        const m = text.match(re);
        return m ? Number(m[1]) : NaN;
    };
    const problem = text.match(/^first problem: +(.*)$/m);
    const gaps = text.match(/^sequence gaps: +(\d+) \((\d+) frames lost\)$/m);
    return {
        frames: grab(/^frames: +(\d+)$/m),
        crc_errors: grab(/^crc errors: +(\d+)$/m),
        malformed: grab(/^malformed: +(\d+)$/m),
        garbage_bytes: grab(/^garbage bytes: +(\d+)$/m),
        gaps: gaps ? Number(gaps[1]) : NaN,
        frames_lost: gaps ? Number(gaps[2]) : NaN,
        restarts: grab(/^sequence restarts: +(\d+)$/m),
        time_jumps: grab(/^time jumps: +(\d+)$/m),
        invalid: grab(/^invalid samples: +(\d+)$/m),
        messages: grab(/^messages: +(\d+)$/m),
        first_problem: problem ? problem[1] : "",
    };
}

/** Reads an estimate CSV: [{t_s, q: [w, x, y, z]}], `#` lines and the header skipped. */
function readEstimateCsv(file) {
    const rows = [];
    for (const line of fs.readFileSync(file, "utf8").split("\n")) {
        if (line === "" || line.startsWith("#") || line.startsWith("t_s")) {
            continue;
        }
        const f = line.split(",").map(Number);
        rows.push({ t_s: f[0], q: [f[1], f[2], f[3], f[4]] });
    }
    return rows;
}

/** Runs imu-sim with `args`; throws with its stderr when it fails. */
function runImuSim(args) {
    execFileSync(imuSim(), args, { stdio: ["ignore", "ignore", "pipe"] });
}

/** `imu-sim decode FILE --mode MODE -o CSV`: {rows, stats, summary}. */
function imuSimDecode(file, mode) {
    const out = file + ".decoded.csv";
    const r = spawnSync(imuSim(), ["decode", file, "--mode", mode, "-o", out], {
        encoding: "utf8",
    });
    const summary = r.stdout + r.stderr;
    if (r.status !== 0 && r.status !== 1) {
        throw new Error(`imu-sim decode ${file}: exit status ${r.status}\n${summary}`);
    }
    const rows = r.status === 0 ? readEstimateCsv(out) : [];
    return { rows, stats: parseSummary(summary), summary };
}

/** A small seeded generator (mulberry32), so a failure names a reproducible stream. */
function rng(seed) {
    let a = seed >>> 0;
    return () => {
        a = (a + 0x6d2b79f5) >>> 0;
        let t = a;
        t = Math.imul(t ^ (t >>> 15), t | 1);
        t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
        return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
    };
}

/**
 * A damaged copy of `bytes`: `flips` bytes XORed with a random non-zero value, plus `drops`
 * deleted bytes and `inserts` random bytes, as a noisy or overrun UART would deliver them.
 */
function corrupt(bytes, seed, { flips = 0, drops = 0, inserts = 0 } = {}) {
    const next = rng(seed);
    const out = Array.from(bytes);
    const at = () => Math.floor(next() * out.length);
    for (let i = 0; i < flips; ++i) {
        out[at()] ^= 1 + Math.floor(next() * 255);
    }
    for (let i = 0; i < drops; ++i) {
        out.splice(at(), 1);
    }
    for (let i = 0; i < inserts; ++i) {
        out.splice(at(), 0, Math.floor(next() * 256));
    }
    return Buffer.from(out);
}

/** The npm packages installed by the ctest fixture (`npm ci` into the build folder). */
function requireFromBuild(name) {
    return require(path.join(env("NODE_MODULES_DIR"), name));
}

/** Debian's chromium, headless, with the flags this machine's closed network needs. */
async function launchChromium() {
    const chromium = process.env.CHROMIUM || "/usr/bin/chromium";
    if (!fs.existsSync(chromium)) {
        // ctest's SKIP_REGULAR_EXPRESSION turns this into a skip, never a silent pass.
        console.log(`SKIPPED: ${chromium} is not installed (toolchain/setup.sh installs it)`);
        process.exit(0);
    }
    const { chromium: pw } = requireFromBuild("playwright-core");
    const profile = fs.mkdtempSync(path.join(workDir(), "profile-"));
    return pw.launchPersistentContext(profile, {
        executablePath: chromium,
        headless: true,
        viewport: { width: 1280, height: 860 },
        args: [
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
        ],
    });
}

/** Throws with `what` when `ok` is false. */
function check(ok, what) {
    if (!ok) {
        throw new Error(what);
    }
}

/** Runs an async test body; any error fails the test with its message. */
function main(body) {
    body().then(
        () => process.exit(0),
        (e) => {
            console.error(`FAILED: ${e && e.stack ? e.stack : e}`);
            process.exit(1);
        },
    );
}

module.exports = {
    env,
    imuSim,
    workDir,
    replayToUart,
    runImuSim,
    parseSummary,
    readEstimateCsv,
    imuSimDecode,
    corrupt,
    requireFromBuild,
    launchChromium,
    check,
    main,
};
