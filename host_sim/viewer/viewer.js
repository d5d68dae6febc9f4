// The viewer page: rows from one source at a time (a board over Web Serial, a capture file
// replayed in the page, or the event stream of `imu-sim view`), shown as a 3D board, angle
// readouts, the status flags, the decoder's counters and scrolling plots (docs/viewer.md).
import { Board3d } from "./board3d.js";
import { ScrollingPlot } from "./plot.js";
import { decodeAll, detectMode, kFlagNames, makeDecoder, newStats } from "./protocol.js";
import { eulerZyxDeg, inclinationErrorDeg, nearestTruth, parseTruthCsv } from "./attitude.js";

const $ = (id) => document.getElementById(id);

/** Live sources keep at most this many rows (the oldest half is dropped beyond it). */
const kMaxLiveRows = 400000;
/** A replay waits at most this long between two rows (a pause, a restart's jump back). */
const kMaxReplayGapS = 1.0;
const kPlotWindowS = 10;

const kCounters = [
    ["frames", "frames"],
    ["crc_errors", "CRC errors"],
    ["malformed", "malformed"],
    ["garbage_bytes", "garbage bytes"],
    ["gaps", "sequence gaps"],
    ["frames_lost", "frames lost"],
    ["restarts", "restarts"],
    ["time_jumps", "time jumps"],
    ["invalid", "invalid samples"],
    ["messages", "messages"],
];
const kBadCounters = new Set(["crc_errors", "malformed", "invalid", "frames_lost"]);

const state = {
    kind: "none", // "capture", "serial", "stream"
    rows: [], // {sequence, t_s, q: [w, x, y, z], flags}; sequence and flags null from a stream
    replayAt: null, // capture: each row's replay time in s
    cursor: -1, // the row shown
    stats: newStats(),
    statsKnown: true, // false for a stream until its end event
    playing: false,
    speed: 1,
    clock: { wall: 0, at: 0 }, // replay time `at` at performance.now() `wall`
    truth: null,
    truthTolerance: 0,
    decodeMs: null,
    dirty: true,
};

let board = null;
const anglePlot = new ScrollingPlot($("plot-angles"), {
    title: "angles (deg)",
    series: [
        { label: "roll", color: "#d03a3a" },
        { label: "pitch", color: "#2f9e44" },
        { label: "yaw", color: "#1c6fd6" },
    ],
    range: [-180, 180],
    window_s: kPlotWindowS,
});
const errorPlot = new ScrollingPlot($("plot-error"), {
    title: "inclination error vs truth (deg)",
    series: [{ label: "error", color: "#8a3ad0" }],
    range: [0, 10],
    window_s: kPlotWindowS,
});

function setSource(text) {
    $("source").textContent = text;
}

function logMessage(text) {
    const li = document.createElement("li");
    li.textContent = text;
    const list = $("messages");
    list.appendChild(li);
    while (list.children.length > 200) {
        list.removeChild(list.firstChild);
    }
    list.scrollTop = list.scrollHeight;
}

function clearMessages() {
    $("messages").replaceChildren();
}

function buildStaticParts() {
    const counters = $("counters");
    for (const [key, label] of kCounters) {
        const tr = document.createElement("tr");
        tr.innerHTML = `<th></th><td id="stat-${key}">0</td>`;
        tr.firstChild.textContent = label;
        counters.appendChild(tr);
    }
    kFlagNames.forEach((name, bit) => {
        const span = document.createElement("span");
        span.id = `flag-${bit}`;
        span.textContent = name;
        $("flags").appendChild(span);
    });
    try {
        board = new Board3d($("scene"));
    } catch (e) {
        $("scene-note").textContent = `3D view unavailable (WebGL): ${e.message}`;
    }
}

// ---- sources ---------------------------------------------------------------------------------

function resetRows(kind) {
    state.kind = kind;
    state.rows = [];
    state.replayAt = null;
    state.cursor = -1;
    state.stats = newStats();
    state.statsKnown = true;
    state.playing = false;
    state.decodeMs = null;
    $("decode-time").textContent = "";
    $("position").disabled = true;
    $("play").disabled = true;
    clearMessages();
    state.dirty = true;
}

function pushLiveRow(row) {
    if (state.rows.length >= kMaxLiveRows) {
        state.rows = state.rows.slice(kMaxLiveRows / 2);
    }
    state.rows.push(row);
    state.cursor = state.rows.length - 1;
    state.dirty = true;
}

/** A capture's bytes, decoded at once and replayed from its first row. */
function loadCapture(name, bytes) {
    stopSerial();
    stopStream();
    resetRows("capture");
    const chosen = $("mode").value;
    const mode = chosen === "auto" ? detectMode(bytes) : chosen;
    const start = performance.now();
    const decoded = decodeAll(bytes, mode);
    state.decodeMs = performance.now() - start;
    state.rows = decoded.rows;
    state.stats = decoded.stats;
    decoded.messages.forEach((m) => logMessage(`device: ${m}`));
    const n = state.rows.length;
    const span = n > 0 ? state.rows[n - 1].t_s - state.rows[0].t_s : 0;
    $("decode-time").textContent =
        `decoded ${n} frames (${span.toFixed(1)} s) in ${state.decodeMs.toFixed(1)} ms`;
    if (n === 0) {
        setSource(`${name}: no valid ${mode} samples (try the other decode mode)`);
        return;
    }
    state.replayAt = new Float64Array(n);
    for (let i = 1; i < n; ++i) {
        const step = state.rows[i].t_s - state.rows[i - 1].t_s;
        state.replayAt[i] =
            state.replayAt[i - 1] + Math.min(Math.max(step, 0), kMaxReplayGapS);
    }
    setSource(`capture ${name} (${mode}, ${bytes.length} bytes)`);
    const position = $("position");
    position.max = String(n - 1);
    position.disabled = false;
    $("play").disabled = false;
    seek(0);
    setPlaying(true);
}

function seek(index) {
    state.cursor = Math.max(0, Math.min(index, state.rows.length - 1));
    state.clock = { wall: performance.now(), at: state.replayAt[state.cursor] };
    state.dirty = true;
}

function setPlaying(on) {
    state.playing = on;
    state.clock = { wall: performance.now(), at: state.replayAt ? state.replayAt[state.cursor] : 0 };
    $("play").textContent = on ? "Pause" : "Play";
}

function advanceReplay(now) {
    if (!state.playing || state.kind !== "capture") {
        return;
    }
    const at = state.clock.at + ((now - state.clock.wall) / 1000) * state.speed;
    const times = state.replayAt;
    let i = state.cursor;
    while (i + 1 < times.length && times[i + 1] <= at) {
        ++i;
    }
    if (i !== state.cursor) {
        state.cursor = i;
        state.dirty = true;
    }
    if (i === times.length - 1) {
        setPlaying(false);
    }
}

async function fileBytes(file) {
    if (file.name.endsWith(".gz")) {
        const stream = file.stream().pipeThrough(new DecompressionStream("gzip"));
        return new Uint8Array(await new Response(stream).arrayBuffer());
    }
    return new Uint8Array(await file.arrayBuffer());
}

/** A truth CSV starts (after `#` lines) with a header naming t_s; a capture never does. */
function looksLikeTruth(bytes) {
    const head = new TextDecoder().decode(bytes.subarray(0, 65536));
    const first = head.split("\n").find((l) => l.trim() !== "" && !l.startsWith("#"));
    return first !== undefined && first.startsWith("t_s,") && first.includes("qw");
}

function loadTruth(name, bytes) {
    try {
        state.truth = parseTruthCsv(new TextDecoder().decode(bytes));
    } catch (e) {
        state.truth = null;
        logMessage(`truth ${name}: ${e.message}`);
        return;
    }
    const t = state.truth.t;
    const steps = [];
    for (let i = 1; i < Math.min(t.length, 200); ++i) {
        steps.push(t[i] - t[i - 1]);
    }
    steps.sort((a, b) => a - b);
    state.truthTolerance = (steps.length ? steps[steps.length >> 1] : 0.01) / 2 + 1e-6;
    logMessage(`truth ${name}: ${t.length} rows, aligned to the first row of the capture`);
    state.dirty = true;
}

async function openFiles(files) {
    const loaded = [];
    for (const file of files) {
        loaded.push({ name: file.name, bytes: await fileBytes(file) });
    }
    // Captures first: the truth is aligned to the capture's first row when drawn.
    for (const f of loaded.filter((f) => !looksLikeTruth(f.bytes))) {
        loadCapture(f.name, f.bytes);
    }
    for (const f of loaded.filter((f) => looksLikeTruth(f.bytes))) {
        loadTruth(f.name, f.bytes);
    }
}

// ---- Web Serial ------------------------------------------------------------------------------

const serial = { port: null, reader: null, decoders: [] };

function makeLiveDecoders() {
    const chosen = $("mode").value;
    const modes = chosen === "auto" ? ["binary", "text"] : [chosen];
    // With auto both decoders read every byte; the one that last gave a sample is shown.
    serial.decoders = modes.map((mode) => {
        const d = makeDecoder(mode, {
            sample: (s) => {
                serial.active = d;
                state.stats = d.stats;
                pushLiveRow({ sequence: s.sequence, t_s: s.time_us / 1e6, q: s.q, flags: s.flags });
            },
            message: (m) => {
                if (serial.active === undefined || serial.active === d) {
                    logMessage(`device: ${m}`);
                }
            },
        });
        d.mode = mode;
        return d;
    });
    serial.active = undefined;
}

async function connectSerial() {
    if (!("serial" in navigator)) {
        setSource("this browser has no Web Serial (use Chromium, Chrome or Edge), or run imu-sim view PORT");
        return;
    }
    let port;
    try {
        port = await navigator.serial.requestPort();
        await port.open({ baudRate: Number($("baud").value) });
    } catch (e) {
        setSource(`serial: ${e.message}`);
        return;
    }
    stopStream();
    resetRows("serial");
    serial.port = port;
    makeLiveDecoders();
    setSource(`board over Web Serial at ${$("baud").value} baud`);
    $("connect").disabled = true;
    $("disconnect").disabled = false;
    $("command-set").disabled = false;
    readSerial(port);
}

async function readSerial(port) {
    while (port.readable && serial.port === port) {
        serial.reader = port.readable.getReader();
        try {
            for (;;) {
                const { value, done } = await serial.reader.read();
                if (done) {
                    break;
                }
                for (const d of serial.decoders) {
                    d.feed(value);
                }
                if (serial.active) {
                    state.stats = serial.active.stats;
                }
                state.dirty = true;
            }
        } catch (e) {
            logMessage(`serial: ${e.message}`); // e.g. a framing error or the cable pulled
        } finally {
            serial.reader.releaseLock();
            serial.reader = null;
        }
    }
}

async function stopSerial() {
    const port = serial.port;
    if (port === null) {
        return;
    }
    serial.port = null;
    if (serial.reader) {
        await serial.reader.cancel().catch(() => {});
    }
    await port.close().catch(() => {});
    $("connect").disabled = false;
    $("disconnect").disabled = true;
    $("command-set").disabled = true;
    setSource("board disconnected");
}

async function sendCommand(line) {
    if (serial.port === null || !serial.port.writable) {
        return;
    }
    const writer = serial.port.writable.getWriter();
    try {
        await writer.write(new TextEncoder().encode(`${line}\n`));
        logMessage(`> ${line}`);
    } finally {
        writer.releaseLock();
    }
    const mode = line.match(/^mode (binary|text)$/);
    if (mode && $("mode").value !== "auto") {
        $("mode").value = mode[1]; // the board answers in the new mode
        makeLiveDecoders();
    }
}

// ---- imu-sim view's event stream -------------------------------------------------------------

let events = null;

function startStream() {
    if (!location.protocol.startsWith("http")) {
        return;
    }
    let greeted = false;
    events = new EventSource("events");
    events.addEventListener("hello", (e) => {
        greeted = true;
        const hello = JSON.parse(e.data);
        resetRows("stream");
        state.statsKnown = false;
        setSource(
            `imu-sim view: ${hello.source} (${hello.mode}, ${hello.live ? "live" : "replayed capture"})`,
        );
    });
    events.addEventListener("row", (e) => {
        const r = JSON.parse(e.data);
        // A live source's rows carry the sample's sequence and flags and the counters so far;
        // a replayed capture's only the time and the quaternion.
        pushLiveRow({ sequence: r.seq ?? null, t_s: r.t_s, q: r.q, flags: r.flags ?? null });
        state.stats.frames = r.frames ?? state.rows.length;
        for (const key of ["crc_errors", "malformed", "gaps"]) {
            if (r[key] !== undefined) {
                state.stats[key] = r[key];
            }
        }
    });
    events.addEventListener("message", (e) => logMessage(`device: ${JSON.parse(e.data).text}`));
    events.addEventListener("end", (e) => {
        const end = JSON.parse(e.data);
        state.stats = end;
        state.statsKnown = true;
        logMessage(`stream ended: ${end.error || end.stopped}`);
        state.dirty = true;
    });
    events.onerror = () => {
        if (!greeted) {
            stopStream(); // not served by imu-sim view with a source: nothing to stream
        }
    };
}

function stopStream() {
    if (events !== null) {
        events.close();
        events = null;
    }
}

// ---- drawing ---------------------------------------------------------------------------------

function truthError(row) {
    if (state.truth === null || state.rows.length === 0) {
        return NaN;
    }
    // The capture's first row is the truth file's first row (a replay of that sample CSV).
    const t = row.t_s - state.rows[0].t_s + state.truth.t_first;
    const k = nearestTruth(state.truth, t, state.truthTolerance);
    return k < 0 ? NaN : inclinationErrorDeg(row.q, state.truth.q[k]);
}

function drawReadouts(row) {
    const e = eulerZyxDeg(row.q);
    $("roll").textContent = `${e.roll.toFixed(2)}°`;
    $("pitch").textContent = `${e.pitch.toFixed(2)}°`;
    $("yaw").textContent = `${e.yaw.toFixed(2)}°`;
    ["w", "x", "y", "z"].forEach((c, i) => {
        $(`q-${c}`).textContent = row.q[i].toFixed(9);
    });
    $("time").textContent = `${row.t_s.toFixed(3)} s`;
    $("sequence").textContent = row.sequence === null ? "-" : String(row.sequence);
    const err = truthError(row);
    $("incl-error").textContent = isFinite(err) ? `${err.toFixed(2)}°` : "-";
    kFlagNames.forEach((_, bit) => {
        const on = row.flags !== null && (row.flags & (1 << bit)) !== 0;
        $(`flag-${bit}`).className = on ? "on" : "";
    });
    if (state.kind === "capture") {
        $("position").value = String(state.cursor);
    }
    $("frame").textContent = `frame ${state.cursor + 1} / ${state.rows.length}`;
}

function drawCounters() {
    for (const [key] of kCounters) {
        const v = state.stats[key];
        const cell = $(`stat-${key}`);
        const known = state.statsKnown || key === "frames";
        cell.textContent = known && v !== undefined ? String(v) : "-";
        cell.className = known && kBadCounters.has(key) && v > 0 ? "bad" : "";
    }
    $("first-problem").textContent = state.stats.first_problem || "";
}

function drawPlots(row) {
    const t = [];
    const values = [[], [], []];
    const errors = [[]];
    const end = row.t_s;
    let first = state.cursor;
    while (first > 0) {
        const prev = state.rows[first - 1].t_s;
        if (prev < end - kPlotWindowS || prev > end) {
            break; // out of the window, or before a restart
        }
        --first;
    }
    const withTruth = state.truth !== null;
    const step = Math.max(1, Math.floor((state.cursor - first + 1) / 4000));
    for (let i = first; i <= state.cursor; i += step) {
        const r = state.rows[i];
        const e = eulerZyxDeg(r.q);
        t.push(r.t_s);
        values[0].push(e.roll);
        values[1].push(e.pitch);
        values[2].push(e.yaw);
        if (withTruth) {
            errors[0].push(truthError(r));
        }
    }
    anglePlot.draw({ t, values }, end);
    errorPlot.canvas.style.display = withTruth ? "block" : "none";
    if (withTruth) {
        errorPlot.draw({ t, values: errors }, end);
    }
}

function frame(now) {
    advanceReplay(now);
    if (state.dirty) {
        state.dirty = false;
        drawCounters();
        const row = state.rows[state.cursor];
        if (row !== undefined) {
            drawReadouts(row);
            drawPlots(row);
            if (board !== null) {
                board.show(row.q);
            }
        } else if (board !== null) {
            board.show([1, 0, 0, 0]);
        }
    }
    requestAnimationFrame(frame);
}

// ---- wiring ----------------------------------------------------------------------------------

function wire() {
    $("connect").addEventListener("click", connectSerial);
    $("disconnect").addEventListener("click", stopSerial);
    $("mode").addEventListener("change", () => {
        if (serial.port !== null) {
            makeLiveDecoders();
        }
    });
    $("capture-file").addEventListener("change", (e) => openFiles(e.target.files));
    $("truth-file").addEventListener("change", (e) => openFiles(e.target.files));
    $("play").addEventListener("click", () => {
        if (!state.playing && state.cursor === state.rows.length - 1) {
            seek(0);
        }
        setPlaying(!state.playing);
    });
    $("speed").addEventListener("change", (e) => {
        state.speed = Number(e.target.value);
        setPlaying(state.playing);
    });
    $("position").addEventListener("input", (e) => {
        setPlaying(false);
        seek(Number(e.target.value));
    });
    for (const button of document.querySelectorAll("[data-command]")) {
        button.addEventListener("click", () => {
            const input = button.dataset.input;
            const arg = input ? ` ${$(input).value.trim()}` : "";
            sendCommand(`${button.dataset.command}${arg}`);
        });
    }
    $("send-line").addEventListener("click", () => sendCommand($("command-line").value.trim()));
    document.body.addEventListener("dragover", (e) => {
        e.preventDefault();
        document.body.classList.add("dragging");
    });
    document.body.addEventListener("dragleave", () => document.body.classList.remove("dragging"));
    document.body.addEventListener("drop", (e) => {
        e.preventDefault();
        document.body.classList.remove("dragging");
        openFiles(e.dataTransfer.files);
    });
}

buildStaticParts();
wire();
startStream();
requestAnimationFrame(frame);
// For the browser tests and the console: the state and the loaders.
window.viewer = { state, loadCapture, loadTruth, seek, setPlaying };
