#!/usr/bin/env python3
"""Opens the built docs site in headless Chromium, as a reader would, and checks one sample page.

    browser_test.py SITE_DIR OUTPUT_DIR [PAGE]

Serves SITE_DIR on 127.0.0.1 and loads PAGE (default 10_full_lighting.html) from a copy of the
site whose page carries a check script: it records every console error, uncaught exception and
failed resource load from the first line of the page on, and once MathJax has typeset the
page writes what it found into the DOM, which `chromium --dump-dom` returns. Fails when an
image did not decode (naturalWidth 0), the math did not render, anything logged an error, or
the page asked the server for a file the site lacks. Saves a screenshot of the page to
OUTPUT_DIR. Exits 77 (skipped) only when chromium is not installed.
"""

import functools
import http.server
import json
import re
import shutil
import subprocess
import sys
import tempfile
import threading
from pathlib import Path

CHECK = """<script>
window.__lit = {errors: []};
window.addEventListener("error", function (e) {
  var t = e.target;
  if (t && t !== window && (t.src || t.href))
    __lit.errors.push("failed to load " + (t.src || t.href));
  else
    __lit.errors.push("uncaught: " + e.message);
}, true);
window.addEventListener("unhandledrejection", function (e) {
  __lit.errors.push("unhandled rejection: " + e.reason);
});
(function () {
  var original = console.error;
  console.error = function () {
    __lit.errors.push("console.error: " + Array.prototype.join.call(arguments, " "));
    original.apply(console, arguments);
  };
})();
function __litReport() {
  var article = document.querySelector("article") || document.body;
  var result = {
    errors: __lit.errors,
    images: Array.prototype.map.call(article.querySelectorAll("img"), function (i) {
      return {src: i.getAttribute("src"), complete: i.complete, naturalWidth: i.naturalWidth};
    }),
    mathjax: typeof MathJax !== "undefined" && !!MathJax.Hub,
    math: Array.prototype.filter.call(document.querySelectorAll(".arithmatex"), function (m) {
      return m.querySelector(".MathJax_CHTML") !== null;
    }).length,
    arithmatex: document.querySelectorAll(".arithmatex").length,
    mathErrors: document.querySelectorAll(".MathJax_Error, .mjx-merror").length
  };
  var out = document.createElement("pre");
  out.id = "lit-docs-check";
  out.textContent = JSON.stringify(result);
  document.body.appendChild(out);
}
window.addEventListener("load", function () {
  if (typeof MathJax !== "undefined" && MathJax.Hub)
    MathJax.Hub.Queue(__litReport);
  else
    __litReport();
});
</script>
"""


def chromium() -> str | None:
    for name in ("chromium", "chromium-browser", "google-chrome"):
        if shutil.which(name):
            return shutil.which(name)
    return None


def run_chromium(binary: str, profile: Path, extra: list[str], url: str) -> subprocess.CompletedProcess:
    command = [binary, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
               "--no-first-run", "--disable-background-networking", "--disable-component-update",
               "--disable-sync", "--disable-extensions", f"--user-data-dir={profile}",
               "--enable-logging=stderr", "--v=0", "--virtual-time-budget=15000", *extra, url]
    return subprocess.run(command, capture_output=True, text=True, timeout=90)


def main() -> int:
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    site, output = Path(sys.argv[1]), Path(sys.argv[2])
    page = sys.argv[3] if len(sys.argv) > 3 else "10_full_lighting.html"
    binary = chromium()
    if binary is None:
        print("chromium is not installed (Debian: chromium): skipped")
        return 77
    if not (site / page).is_file():
        if not shutil.which("mkdocs"):
            print("mkdocs is not installed, so there is no site: skipped")
            return 77
        print(f"FAIL: {site / page} does not exist (the docs_site test builds it)")
        return 1
    output.mkdir(parents=True, exist_ok=True)

    with tempfile.TemporaryDirectory(prefix="lit-docs-") as temp:
        temp = Path(temp)
        served = temp / "site"
        shutil.copytree(site, served)
        html = (served / page).read_text()
        head = re.search(r"<head[^>]*>", html)
        if not head:
            print(f"FAIL: {page} has no <head>")
            return 1
        (served / ("check-" + page)).write_text(html[:head.end()] + CHECK + html[head.end():])

        missing = []

        class Handler(http.server.SimpleHTTPRequestHandler):
            def log_message(self, format, *args):
                pass

            def send_error(self, code, message=None, explain=None):
                missing.append(f"{code} {self.path}")
                super().send_error(code, message, explain)

        server = http.server.ThreadingHTTPServer(
            ("127.0.0.1", 0), functools.partial(Handler, directory=str(served)))
        threading.Thread(target=server.serve_forever, daemon=True).start()
        base = f"http://127.0.0.1:{server.server_address[1]}/"
        try:
            # One browser start for both: the DOM once the page has loaded, and how it looks
            # (the report the check script appends sits below the first screen).
            shot = output / (Path(page).stem + ".png")
            shot.unlink(missing_ok=True)
            dom = run_chromium(binary, temp / "profile",
                               ["--dump-dom", f"--screenshot={shot}", "--window-size=1200,900",
                                "--hide-scrollbars"], base + "check-" + page)
        finally:
            server.shutdown()

    failures = []
    match = re.search(r'<pre id="lit-docs-check">(.*?)</pre>', dom.stdout, re.S)
    if not match:
        failures.append("the check script did not report (page did not finish loading?)\n"
                        + dom.stderr[-3000:])
        result = {}
    else:
        result = json.loads(match.group(1).replace("&quot;", '"').replace("&amp;", "&")
                            .replace("&lt;", "<").replace("&gt;", ">"))
    for error in result.get("errors", []):
        failures.append(f"error in the page: {error}")
    images = result.get("images", [])
    if result and not images:
        failures.append(f"{page} shows no image")
    for image in images:
        if not image["complete"] or image["naturalWidth"] <= 0:
            failures.append(f"image {image['src']} did not decode (naturalWidth "
                            f"{image['naturalWidth']})")
    if result and not result.get("mathjax"):
        failures.append("MathJax did not load")
    if result and (result.get("arithmatex", 0) == 0
                   or result.get("math", 0) != result.get("arithmatex", 0)):
        failures.append(f"no rendered math: {result.get('arithmatex')} math blocks, "
                        f"{result.get('math')} typeset")
    if result.get("mathErrors"):
        failures.append(f"{result['mathErrors']} math errors")
    # Chromium logs console messages as CONSOLE lines; an error-level one fails the test too.
    for line in dom.stderr.splitlines():
        if "CONSOLE" in line and ("ERROR" in line or "Uncaught" in line):
            failures.append(f"console: {line.strip()}")
    for request in missing:
        if not request.endswith("/favicon.ico"):
            failures.append(f"the page asked for a file the site lacks: {request}")
    if dom.returncode != 0 or not shot.is_file() or shot.stat().st_size == 0:
        failures.append(f"no screenshot ({dom.returncode}):\n{dom.stderr[-2000:]}")

    print(f"{page}: {len(images)} images, {result.get('math', 0)} of "
          f"{result.get('arithmatex', 0)} math blocks typeset, screenshot {shot}")
    for failure in failures:
        print(f"FAIL: {failure}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
