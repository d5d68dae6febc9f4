// A static file server on 127.0.0.1 for the page tests: the viewer folder as a plain web server
// (no event stream) would serve it, so that the page's own decoding is what is tested.
"use strict";
const http = require("node:http");
const fs = require("node:fs");
const path = require("node:path");

const kTypes = { ".html": "text/html", ".js": "text/javascript", ".css": "text/css" };

function serveDirectory(root) {
    const server = http.createServer((req, res) => {
        const name = decodeURIComponent(new URL(req.url, "http://x").pathname).slice(1);
        const file = path.resolve(root, name || "index.html");
        if (!file.startsWith(path.resolve(root) + path.sep) || !fs.existsSync(file)) {
            res.writeHead(404).end();
            return;
        }
        const type = kTypes[path.extname(file)] || "application/octet-stream";
        res.writeHead(200, { "Content-Type": type }).end(fs.readFileSync(file));
    });
    return new Promise((resolve) => {
        server.listen(0, "127.0.0.1", () =>
            resolve({
                url: `http://127.0.0.1:${server.address().port}`,
                close: () => server.close(),
            }),
        );
    });
}

module.exports = { serveDirectory };
