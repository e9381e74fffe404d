#!/usr/bin/env python3
"""Builds the course in docs/ from its page sources (Python 3 standard library only).

A page source, docs/pages/NN_name.md, quotes code by tag instead of pasting it. A line

    --8<-- "shaders/common/lighting.glsl:diffuse_term"

becomes a fenced code block holding the lines between `docs:begin diffuse_term` and
`docs:end diffuse_term` in that file (paths from the repository root). A missing file, a missing
or repeated tag, or an unclosed region is an error, so a renamed tag fails the docs build. Each
page ends with links to the pages before and after it, by their numbers.

    build_docs.py pages [--check]      expand docs/pages/*.md into docs/*.md (--check: only
                                       fail when a committed page is out of date)
    build_docs.py check-images         fail when a page shows an image docs/images/ lacks, or
                                       one docs/images.txt does not list (the plots the bench
                                       writes into docs/images/performance/ aside), or
                                       docs/images.txt lists one twice
    build_docs.py images --bin DIR [--only NAME...]
                                       render the pictures docs/images.txt lists, headless,
                                       into docs/images/
    build_docs.py site --out DIR [--mathjax DIR] [--mkdocs CMD] [--skip-without-mkdocs]
                                       stage the site's input in DIR/src (pages, images,
                                       MathJax) and build it with mkdocs --strict into DIR/site

The expanded pages are committed, so docs/ reads as a course on any Git host, code included;
the test docs_pages_current keeps them equal to what their sources expand to.
"""

import argparse
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent
ROOT = DOCS.parent
PAGES = DOCS / "pages"
IMAGES = DOCS / "images"
IMAGE_LIST = DOCS / "images.txt"
# Plots bench/bench.py writes with docs/performance.md: measurements, not renders of a sample,
# so docs/images.txt does not list them and the sample tests do not re-render them.
BENCH_IMAGES = "performance/"
# Pages written by hand (no includes), copied into the site as they are.
HAND_WRITTEN = ["index.md", "testing.md", "performance.md"]

INCLUDE = re.compile(r'^--8<-- "([^":]+):([A-Za-z0-9_.-]+)"\s*$')
LANGUAGES = {".glsl": "glsl", ".vert": "glsl", ".frag": "glsl", ".comp": "glsl",
             ".h": "cpp", ".hpp": "cpp", ".cpp": "cpp"}
IMAGE_REF = re.compile(r'(?:!\[[^\]]*\]\(|<img [^>]*src=")(images/[^)"\s]+)')


class DocsError(Exception):
    pass


def region(path: str, tag: str) -> list[str]:
    """The lines between `docs:begin TAG` and `docs:end TAG` in PATH, dedented."""
    file = ROOT / path
    if not file.is_file():
        raise DocsError(f"{path}: no such file")
    begin = re.compile(r"docs:begin\s+" + re.escape(tag) + r"\s*$")
    end = re.compile(r"docs:end\s+" + re.escape(tag) + r"\s*$")
    lines = file.read_text().splitlines()
    starts = [i for i, line in enumerate(lines) if begin.search(line)]
    ends = [i for i, line in enumerate(lines) if end.search(line)]
    if not starts:
        raise DocsError(f"{path}: no tag 'docs:begin {tag}'")
    if len(starts) > 1 or len(ends) > 1:
        raise DocsError(f"{path}: tag '{tag}' appears more than once")
    if not ends or ends[0] < starts[0]:
        raise DocsError(f"{path}: 'docs:begin {tag}' has no 'docs:end {tag}' after it")
    body = lines[starts[0] + 1:ends[0]]
    if not any(line.strip() for line in body):
        raise DocsError(f"{path}: region '{tag}' is empty")
    indent = min(len(line) - len(line.lstrip()) for line in body if line.strip())
    return [line[indent:] for line in body]


def title(source: Path) -> str:
    """A page's title: its first line, `# NN Title`."""
    first = source.read_text().split("\n", 1)[0]
    if not first.startswith("# "):
        raise DocsError(f"docs/pages/{source.name}:1: a page starts with `# NN Title`")
    return first[2:].strip()


def footer(source: Path) -> str:
    """The links to the pages before and after this one, in course order (the pages' numbers)."""
    pages = page_sources()
    at = pages.index(source)
    links = []
    if at > 0:
        links.append(f"Previous: [{pages[at - 1].name[:2]}]({pages[at - 1].name}).")
    if at + 1 < len(pages):
        links.append(f"Next: [{title(pages[at + 1])}]({pages[at + 1].name}).")
    return " ".join(links)


def expand(source: Path) -> str:
    out = [f"<!-- Generated from docs/pages/{source.name} by docs/build_docs.py: edit that "
           "file, then run `cmake --build --preset default --target docs_pages`. -->"]
    for number, line in enumerate(source.read_text().splitlines(), 1):
        if line.startswith(("Previous: [", "Next: [")):
            raise DocsError(f"docs/pages/{source.name}:{number}: the links to the previous and "
                            "next pages are written by build_docs.py; remove this line")
        match = INCLUDE.match(line)
        if not match:
            out.append(line)
            continue
        path, tag = match.groups()
        try:
            body = region(path, tag)
        except DocsError as e:
            raise DocsError(f"docs/pages/{source.name}:{number}: {e}") from None
        language = LANGUAGES.get(Path(path).suffix, "")
        out += [f"```{language}", f"// {path}", *body, "```"]
    while out and not out[-1].strip():
        out.pop()
    return "\n".join(out + ["", footer(source)]) + "\n"


def page_sources() -> list[Path]:
    return sorted(PAGES.glob("*.md"))


def cmd_pages(args) -> int:
    stale = []
    for source in page_sources():
        text = expand(source)
        target = DOCS / source.name
        if args.check:
            if not target.is_file() or target.read_text() != text:
                stale.append(f"docs/{source.name}")
        else:
            if not target.is_file() or target.read_text() != text:
                target.write_text(text)
                print(f"wrote docs/{source.name}")
    if stale:
        raise DocsError(f"out of date with docs/pages/: {', '.join(stale)}: run "
                        "`cmake --build --preset default --target docs_pages`")
    return 0


def image_list() -> list[tuple[str, str, str, list[str]]]:
    """docs/images.txt: `output.png  sample  WxH  [sample arguments...]` per line."""
    entries, seen = [], set()
    for number, line in enumerate(IMAGE_LIST.read_text().splitlines(), 1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        fields = shlex.split(line)
        if len(fields) < 3 or not fields[0].endswith(".png"):
            raise DocsError(f"docs/images.txt:{number}: expected `NAME.png SAMPLE WxH [ARGS]`")
        if fields[0] in seen:
            raise DocsError(f"docs/images.txt:{number}: {fields[0]} is listed twice")
        seen.add(fields[0])
        entries.append((fields[0], fields[1], fields[2], fields[3:]))
    return entries


def cmd_check_images(args) -> int:
    listed = {name for name, *_ in image_list()}
    problems = []
    pages = [DOCS / name for name in HAND_WRITTEN] + page_sources()
    for page in pages:
        for ref in IMAGE_REF.findall(page.read_text()):
            name = ref[len("images/"):]
            where = page.relative_to(ROOT)
            if not (IMAGES / name).is_file():
                problems.append(f"{where} shows {ref}, which docs/images/ does not have")
            if name not in listed and not name.startswith(BENCH_IMAGES):
                problems.append(f"{where} shows {ref}, which docs/images.txt does not list")
    if problems:
        raise DocsError("\n".join(problems))
    return 0


def cmd_images(args) -> int:
    entries = image_list()
    if args.only:
        entries = [e for e in entries if e[0] in args.only or e[1] in args.only]
    IMAGES.mkdir(exist_ok=True)
    for name, sample, size, extra in entries:
        command = [str(Path(args.bin) / sample), "--headless", "--validation", "--size", size,
                   "--output", str(IMAGES / name), *extra]
        print(" ".join(shlex.quote(c) for c in command), flush=True)
        result = subprocess.run(command, capture_output=True, text=True)
        if result.returncode != 0 or "validation" in result.stderr.lower():
            raise DocsError(f"{sample} failed ({result.returncode}):\n{result.stderr}")
    return 0


# What the pages' math needs of MathJax 2.7: the TeX input and the CommonHTML output with its
# TeX fonts. Copied into the built site so it renders without any network access.
MATHJAX_PARTS = ["MathJax.js", "config/TeX-AMS_CHTML.js", "extensions", "jax/input/TeX",
                 "jax/output/CommonHTML", "jax/element", "fonts/HTML-CSS/TeX/woff",
                 "localization/en"]


def cmd_site(args) -> int:
    if args.skip_without_mkdocs and not shutil.which(shlex.split(args.mkdocs)[0]):
        print(f"{args.mkdocs} is not installed (Debian: mkdocs mkdocs-material): skipped")
        return 77
    out = Path(args.out).resolve()
    src = out / "src"
    if src.exists():
        shutil.rmtree(src)
    src.mkdir(parents=True)
    for name in HAND_WRITTEN:
        shutil.copy(DOCS / name, src / name)
    for source in page_sources():
        (src / source.name).write_text(expand(source))
    shutil.copytree(IMAGES, src / "images")
    shutil.copytree(DOCS / "site" / "javascripts", src / "javascripts")
    mathjax = Path(args.mathjax)
    if not (mathjax / "MathJax.js").is_file():
        raise DocsError(f"{mathjax}/MathJax.js not found (Debian: libjs-mathjax)")
    for part in MATHJAX_PARTS:
        source, target = mathjax / part, src / "mathjax" / part
        target.parent.mkdir(parents=True, exist_ok=True)
        if source.is_dir():
            shutil.copytree(source, target)
        else:
            shutil.copy(source, target)
    config = (DOCS / "mkdocs.yml").read_text()
    (out / "mkdocs.yml").write_text(config)
    command = [*shlex.split(args.mkdocs), "build", "--strict", "--clean", "--config-file",
               str(out / "mkdocs.yml")]
    result = subprocess.run(command, cwd=out, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True)
    # mkdocs logs each DeprecationWarning of the Python packages it runs, as an INFO line and
    # the indented lines of a traceback: Debian's jinja2 gives one on every build. Not shown.
    deprecation = False
    for line in result.stdout.splitlines():
        if line.startswith("INFO") and "DeprecationWarning:" in line:
            deprecation = True
        elif not deprecation or (line.strip() and not line.startswith(" ")):
            deprecation = False
            print(line)
    if result.returncode != 0:
        raise DocsError("mkdocs build --strict failed")
    print(f"site: {out / 'site' / 'index.html'}")
    return 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True)
    pages = commands.add_parser("pages")
    pages.add_argument("--check", action="store_true")
    pages.set_defaults(run=cmd_pages)
    commands.add_parser("check-images").set_defaults(run=cmd_check_images)
    images = commands.add_parser("images")
    images.add_argument("--bin", required=True)
    images.add_argument("--only", nargs="*")
    images.set_defaults(run=cmd_images)
    site = commands.add_parser("site")
    site.add_argument("--out", required=True)
    site.add_argument("--mathjax", default="/usr/share/javascript/mathjax")
    site.add_argument("--mkdocs", default="mkdocs")
    site.add_argument("--skip-without-mkdocs", action="store_true",
                      help="exit with 77 (a skipped test) when mkdocs is not installed")
    site.set_defaults(run=cmd_site)
    args = parser.parse_args()
    try:
        return args.run(args)
    except DocsError as e:
        print(f"build_docs.py: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
