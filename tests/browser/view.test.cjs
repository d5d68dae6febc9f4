// `imu-sim view`: serves the embedded page (the right content types, traversal refused) and
// streams decoded rows as server-sent events: a CAPTURE replayed (the rows of imu-sim decode,
// then the counters), a PORT (here a FIFO) live; the page served by it shows the stream in
// chromium; Ctrl-C (SIGINT) ends it with exit status 0.
"use strict";
const { spawn, execFileSync } = require("node:child_process");
const fs = require("node:fs");
const path = require("node:path");
const c = require("./common.cjs");

/** Starts imu-sim view with `args`; resolves to {proc, url} once it printed its URL. */
function startView(args) {
    const proc = spawn(c.imuSim(), ["view", ...args], { stdio: ["ignore", "pipe", "pipe"] });
    let out = "";
    let err = "";
    proc.stderr.on("data", (d) => (err += d));
    return new Promise((resolve, reject) => {
        const timer = setTimeout(() => reject(new Error(`no URL printed: ${out}${err}`)), 10000);
        proc.stdout.on("data", (d) => {
            out += d;
            const m = out.match(/^view: (http:\/\/127\.0\.0\.1:\d+\/)$/m);
            if (m) {
                clearTimeout(timer);
                resolve({ proc, url: m[1], output: () => out + err });
            }
        });
        proc.on("exit", (code) => reject(new Error(`imu-sim view exited ${code}: ${out}${err}`)));
    });
}

function stopView(view) {
    return new Promise((resolve) => {
        view.proc.removeAllListeners("exit");
        view.proc.on("exit", (code, signal) => resolve({ code, signal }));
        view.proc.kill("SIGINT");
    });
}

/** Reads /events until `until(events)` holds; the events as {event, data}. */
async function readEvents(url, until, timeoutMs = 20000) {
    const controller = new AbortController();
    const timer = setTimeout(() => controller.abort(), timeoutMs);
    const res = await fetch(url + "events", { signal: controller.signal });
    c.check(res.status === 200, `GET /events: ${res.status}`);
    c.check(res.headers.get("content-type") === "text/event-stream", "events content type");
    const events = [];
    let text = "";
    const decoder = new TextDecoder();
    try {
        for await (const chunk of res.body) {
            text += decoder.decode(chunk, { stream: true });
            let end;
            while ((end = text.indexOf("\n\n")) >= 0) {
                const block = text.slice(0, end);
                text = text.slice(end + 2);
                const name = block.match(/^event: (.*)$/m);
                const data = block.match(/^data: (.*)$/m);
                events.push({ event: name ? name[1] : "message", data: JSON.parse(data[1]) });
            }
            if (until(events)) {
                break;
            }
        }
    } finally {
        clearTimeout(timer);
        controller.abort();
    }
    return events;
}

c.main(async () => {
    const work = c.workDir();
    const capture = path.join(work, "broad02.bin");
    c.replayToUart(path.join(c.env("TEST_DATA_DIR"), "e2e", "broad_02_first70s.csv.gz"), "binary", capture);
    const host = c.imuSimDecode(capture, "binary");

    const view = await startView([capture, "--speed", "1000"]);
    try {
        const expectType = async (p, type) => {
            const res = await fetch(view.url + p);
            c.check(res.status === 200, `GET /${p}: ${res.status}`);
            c.check(res.headers.get("content-type") === type, `GET /${p}: ${res.headers.get("content-type")}`);
            return res.text();
        };
        const index = await expectType("", "text/html; charset=utf-8");
        c.check(index.includes("viewer.js"), "the page at / is not the viewer");
        await expectType("viewer.js", "text/javascript; charset=utf-8");
        const three = await expectType("vendor/three.module.min.js", "text/javascript; charset=utf-8");
        c.check(three.length === fs.statSync(path.join(c.env("VIEWER_DIR"), "vendor", "three.module.min.js")).size,
                "the embedded three.js differs in size from the vendored file");
        for (const bad of ["/../CMakeLists.txt", "/%2e%2e/CMakeLists.txt", "/vendor/..%2f..%2fREADME.md",
                           "/.git/config"]) {
            // Raw requests: fetch would normalise the path first.
            const status = execFileSync("curl", ["-s", "-o", "/dev/null", "-w", "%{http_code}", "--path-as-is",
                                                 view.url.slice(0, -1) + bad], { encoding: "utf8" });
            c.check(status === "400", `GET ${bad}: ${status}, expected 400`);
        }
        c.check((await fetch(view.url + "nothing.js")).status === 404, "GET of a missing file");
        c.check((await fetch(view.url, { method: "POST" })).status === 405, "POST");

        const events = await readEvents(view.url, (e) => e.some((x) => x.event === "end"));
        c.check(events[0].event === "hello" && events[0].data.rows === host.rows.length, "hello event");
        const rows = events.filter((e) => e.event === "row").map((e) => e.data);
        c.check(rows.length === host.rows.length, `${rows.length} rows streamed, imu-sim decode ${host.rows.length}`);
        rows.forEach((r, i) => {
            const h = host.rows[i];
            c.check(r.t_s.toFixed(6) === h.t_s.toFixed(6) && r.q.every((v, k) => v === h.q[k]),
                    `row ${i}: ${JSON.stringify(r)} vs ${JSON.stringify(h)}`);
        });
        const end = events.find((e) => e.event === "end").data;
        for (const key of ["frames", "crc_errors", "malformed", "garbage_bytes", "messages"]) {
            c.check(end[key] === host.stats[key], `end event ${key}: ${end[key]} vs ${host.stats[key]}`);
        }
        console.log(`GET /events: hello, ${rows.length} rows equal to imu-sim decode, end with the counters`);

        // The page it serves shows the stream.
        const browser = await c.launchChromium();
        try {
            const page = await browser.newPage();
            await page.goto(view.url);
            await page.waitForFunction((n) => document.getElementById("frame").textContent === `frame ${n} / ${n}`,
                                       host.rows.length, { timeout: 30000 });
            const q = await page.evaluate(() =>
                ["w", "x", "y", "z"].map((k) => Number(document.getElementById(`q-${k}`).textContent)));
            const last = host.rows[host.rows.length - 1].q;
            c.check(q.every((v, k) => Math.abs(v - last[k]) <= 1e-6), `the page shows ${q}, last row ${last}`);
            c.check((await page.textContent("#source")).startsWith("imu-sim view: "), "stream source");
            await page.screenshot({ path: path.join(work, "viewer_stream.png") });
            console.log("the page served by imu-sim view shows the streamed rows");
        } finally {
            await browser.close();
        }
    } finally {
        const r = await stopView(view);
        c.check(r.code === 0, `imu-sim view after SIGINT: exit ${r.code} ${r.signal}`);
    }

    // Live: a FIFO as the PORT, written after the page's client connected.
    const fifo = path.join(work, "live.fifo");
    fs.rmSync(fifo, { force: true });
    execFileSync("mkfifo", [fifo]);
    const live = await startView([fifo]);
    try {
        const bytes = fs.readFileSync(capture).subarray(0, 30 * 500 + 7);
        const part = path.join(work, "live_part.bin");
        fs.writeFileSync(part, bytes);
        const expected = c.imuSimDecode(part, "binary");
        const got = readEvents(live.url, (e) => e.some((x) => x.event === "end"));
        await new Promise((r) => setTimeout(r, 300));
        fs.writeFileSync(fifo, bytes);
        const events = await got;
        c.check(events[0].event === "hello" && events[0].data.live === true, "live hello");
        const rows = events.filter((e) => e.event === "row").map((e) => e.data);
        c.check(rows.length === expected.rows.length,
                `${rows.length} live rows, imu-sim decode ${expected.rows.length}`);
        rows.forEach((r, i) => c.check(r.q.every((v, k) => v === expected.rows[i].q[k]), `live row ${i}`));
        console.log(`live from a FIFO: ${rows.length} rows streamed as they were decoded`);
    } finally {
        const r = await stopView(live);
        c.check(r.code === 0, `imu-sim view (live) after SIGINT: exit ${r.code} ${r.signal}`);
    }
});
