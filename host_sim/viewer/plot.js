// A scrolling time plot on a canvas: the last `window_s` seconds up to the current row.

export class ScrollingPlot {
    /** series: [{label, color}], range: [min, max] of the y axis (fixed, so motion reads). */
    constructor(canvas, { title, series, range, window_s = 10 }) {
        this.canvas = canvas;
        this.title = title;
        this.series = series;
        this.range = range;
        this.window_s = window_s;
    }

    /**
     * points: {t: times in s, values: one array per series}, oldest first, all within the
     * window ending at t_end. Draws at most two points per pixel column.
     */
    draw(points, t_end) {
        const c = this.canvas;
        const width = c.clientWidth || c.width;
        if (c.width !== width) {
            c.width = width;
        }
        const ctx = c.getContext("2d");
        const h = c.height;
        const left = 44;
        const [lo, hi] = this.range;
        const x = (t) => left + ((t - (t_end - this.window_s)) / this.window_s) * (width - left - 8);
        const y = (v) => 14 + ((hi - v) / (hi - lo)) * (h - 28);
        ctx.clearRect(0, 0, width, h);
        ctx.font = "11px system-ui, sans-serif";
        ctx.strokeStyle = "#e3e5ea";
        ctx.fillStyle = "#667";
        ctx.lineWidth = 1;
        const ticks = 4;
        for (let k = 0; k <= ticks; ++k) {
            const v = lo + ((hi - lo) * k) / ticks;
            ctx.beginPath();
            ctx.moveTo(left, y(v));
            ctx.lineTo(width - 8, y(v));
            ctx.stroke();
            ctx.fillText(v.toFixed(0), 4, y(v) + 4);
        }
        ctx.fillStyle = "#222";
        ctx.fillText(this.title, left + 4, 11);
        let lx = left + 8 + ctx.measureText(this.title).width + 12;
        const n = points.t.length;
        const step = Math.max(1, Math.floor(n / (2 * width)));
        this.series.forEach((s, k) => {
            ctx.fillStyle = s.color;
            ctx.fillText(s.label, lx, 11);
            lx += ctx.measureText(s.label).width + 12;
            ctx.strokeStyle = s.color;
            ctx.lineWidth = 1.5;
            ctx.beginPath();
            let pen = false;
            for (let i = 0; i < n; i += step) {
                const v = points.values[k][i];
                if (!isFinite(v)) {
                    pen = false;
                    continue;
                }
                const px = x(points.t[i]);
                const py = y(Math.max(lo, Math.min(hi, v)));
                if (pen) {
                    ctx.lineTo(px, py);
                } else {
                    ctx.moveTo(px, py);
                }
                pen = true;
            }
            ctx.stroke();
        });
    }
}
