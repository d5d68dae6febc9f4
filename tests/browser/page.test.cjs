// The viewer page in Debian's chromium: a capture made by the C++ encoder, chosen with the
// page's file input, is decoded and replayed; after seeking to frame N the displayed quaternion
// is row N of `imu-sim decode` (to 1e-6); a damaged capture shows the decoder's CRC error
// count; 60 s of 1 kHz frames decode in under a second in the page (the time is printed); the
// truth CSV beside a BROAD capture draws the inclination error. Screenshots go to WORK_DIR
// (viewer.png is the one docs/viewer.png is copied from).
"use strict";
const fs = require("node:fs");
const path = require("node:path");
const c = require("./common.cjs");
const { serveDirectory } = require("./static_server.cjs");

async function openCapture(page, files) {
    // The previous capture's line goes first, so the wait below is for this one.
    await page.evaluate(() => { document.getElementById("decode-time").textContent = ""; });
    await page.setInputFiles("#capture-file", files);
    await page.waitForFunction(() => document.getElementById("decode-time").textContent !== "");
}

async function displayedQuaternion(page) {
    return page.evaluate(() =>
        ["w", "x", "y", "z"].map((k) => Number(document.getElementById(`q-${k}`).textContent)),
    );
}

async function seek(page, index) {
    await page.evaluate((i) => {
        const slider = document.getElementById("position");
        slider.value = String(i);
        slider.dispatchEvent(new Event("input"));
    }, index);
    await page.waitForFunction(
        (i) => document.getElementById("frame").textContent.startsWith(`frame ${i + 1} /`),
        index,
    );
}

async function counter(page, key) {
    return Number(await page.textContent(`#stat-${key}`));
}

c.main(async () => {
    const work = c.workDir();
    const data = c.env("TEST_DATA_DIR");
    const broad = path.join(data, "e2e", "broad_02_first70s.csv.gz");
    const capture = path.join(work, "broad02.bin");
    c.replayToUart(broad, "binary", capture);
    const host = c.imuSimDecode(capture, "binary");
    const damagedFile = path.join(work, "broad02_damaged.bin");
    fs.writeFileSync(damagedFile, c.corrupt(fs.readFileSync(capture), 42, { flips: 300 }));
    const damaged = c.imuSimDecode(damagedFile, "binary");
    c.check(damaged.stats.crc_errors > 0, "the damaged capture has no CRC error");

    // 60 s at 1 kHz, output every sample: 60001 binary frames.
    const trace = path.join(work, "smooth_1khz.trace");
    c.runImuSim(["gen", "--scenario", "smooth", "--rate", "1000", "--duration", "60",
                 "--seed", "3", "-o", trace]);
    const fast = path.join(work, "smooth_1khz.bin");
    c.replayToUart(trace, "binary", fast);

    const server = await serveDirectory(c.env("VIEWER_DIR"));
    const browser = await c.launchChromium();
    try {
        const page = await browser.newPage();
        const errors = [];
        page.on("pageerror", (e) => errors.push(e.message));
        page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
        // The page asks for imu-sim view's event stream; a plain web server has none.
        page.on("response", (r) => r.status() >= 400 && !r.url().endsWith("/events") &&
                                   errors.push(`${r.status()} ${r.url()}`));
        await page.goto(`${server.url}/index.html`);
        await page.waitForFunction(() => window.viewer !== undefined);

        await openCapture(page, capture);
        c.check((await counter(page, "frames")) === host.rows.length,
                `the page shows ${await counter(page, "frames")} frames, imu-sim decode ${host.rows.length}`);
        for (const n of [0, 1, 999, 12345, host.rows.length - 1]) {
            await seek(page, n);
            const q = await displayedQuaternion(page);
            const worst = Math.max(...q.map((v, k) => Math.abs(v - host.rows[n].q[k])));
            c.check(worst <= 1e-6, `frame ${n}: the page shows ${q}, imu-sim decode ${host.rows[n].q}`);
        }
        console.log(`displayed quaternion = imu-sim decode row N for 5 frames of ${host.rows.length}`);

        // The BROAD capture with its truth beside it, mid-motion, is the documentation's picture.
        await page.setInputFiles("#truth-file", broad);
        await page.waitForFunction(() => document.getElementById("incl-error").textContent !== "-"
                                         || window.viewer.state.truth !== null);
        await seek(page, 16000);
        // The readout follows on the next drawn frame: wait for it, however busy the machine.
        await page.waitForFunction(() =>
            /^\d+\.\d\d°$/.test(document.getElementById("incl-error").textContent));
        const incl = await page.textContent("#incl-error");
        c.check(/^\d+\.\d\d°$/.test(incl) && parseFloat(incl) < 10,
                `inclination error at frame 16000: '${incl}', expected under 10°`);
        await page.screenshot({ path: path.join(work, "viewer.png"), fullPage: true });
        console.log(`inclination error at frame 16000: ${incl}; screenshot ${work}/viewer.png`);

        await openCapture(page, damagedFile);
        const crc = await counter(page, "crc_errors");
        c.check(crc === damaged.stats.crc_errors,
                `the page shows ${crc} CRC errors, imu-sim decode ${damaged.stats.crc_errors}`);
        c.check((await counter(page, "frames")) === damaged.rows.length, "frames differ (damaged)");
        await seek(page, 5000);
        const q = await displayedQuaternion(page);
        c.check(q.every((v, k) => Math.abs(v - damaged.rows[5000].q[k]) <= 1e-6),
                `damaged capture, frame 5000: ${q} vs ${damaged.rows[5000].q}`);
        await page.screenshot({ path: path.join(work, "viewer_damaged.png") });
        console.log(`damaged capture: ${crc} CRC errors shown, as imu-sim decode counts`);

        const timings = [];
        for (let k = 0; k < 3; ++k) {
            await page.setInputFiles("#capture-file", []);
            await openCapture(page, fast);
            timings.push(await page.evaluate(() => window.viewer.state.decodeMs));
        }
        const frames = await counter(page, "frames");
        c.check(frames === 60001, `the 1 kHz capture gave ${frames} frames, expected 60001`);
        const best = Math.min(...timings);
        console.log(`decoding 60 s of 1 kHz frames (${fs.statSync(fast).size} bytes, ${frames} ` +
                    `frames) in the page: ${timings.map((t) => t.toFixed(1)).join(", ")} ms`);
        // The best of three: a busy machine (a parallel build) slows one run, not the decoder.
        c.check(best < 1000, `decoding took at best ${best} ms (limit 1000)`);
        // Failed loads are listed by the response handler, which knows their address.
        const real = errors.filter((e) => !e.startsWith("Failed to load resource"));
        c.check(real.length === 0, `errors in the page: ${real.join("; ")}`);
    } finally {
        await browser.close();
        server.close();
    }
});
