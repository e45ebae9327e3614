#!/usr/bin/env python3
"""The manual's checks (CTest label `docs`), one mode per test:

  check_docs.py sphinx SRC OUT       build the manual with warnings as errors (exit 77, a skip, without Sphinx)
  check_docs.py links OUT            every internal link and anchor of the built HTML resolves; no file:// links
  check_docs.py tables BINARY ROOT   docs/reference/generated/ is what `BINARY manual-tables` prints today,
                                     and the reference pages include it (so every command, option, model key
                                     and scenario key the code accepts is in the reference)
  check_docs.py help BINARY ROOT     every command's --help ends with an example and a manual page that exists,
                                     and README's command list names every command
  check_docs.py pages ROOT           README <= 250 lines; no page speaks of issues or sessions
"""
import html.parser
import importlib.util
import os
import re
import subprocess
import sys
import urllib.parse

TABLES = ("commands", "model-keys", "scenario-keys")
# Which hand-written reference page includes which generated table.
INCLUDED_BY = {"commands": "commands.md", "model-keys": "model-keys.md", "scenario-keys": "scenario-keys.md"}


def fail(msg):
    print("check_docs: " + msg, file=sys.stderr)
    sys.exit(1)


def sphinx(src, out):
    missing = [m for m in ("sphinx", "myst_parser", "furo") if importlib.util.find_spec(m) is None]
    if missing:
        print("SKIP: the manual needs Debian's python3-sphinx, python3-myst-parser and furo "
              "(bash tools/setup.sh installs them); missing: " + ", ".join(missing))
        sys.exit(77)
    r = subprocess.run([sys.executable, "-m", "sphinx", "-W", "--keep-going", "-E", "-q", "-b", "html", src, out])
    if r.returncode != 0:
        fail("sphinx-build -W failed (warnings are errors)")
    print("docs built with no warnings: %s/index.html" % out)


class Links(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.links, self.ids = [], set()

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if a.get("id"):
            self.ids.add(a["id"])
        if tag == "a" and a.get("name"):
            self.ids.add(a["name"])
        for key in ("href", "src"):
            if a.get(key) and tag in ("a", "img", "link", "script"):
                self.links.append(a[key])


def links(out):
    if not os.path.isdir(out):
        print("SKIP: no built manual at %s (docs_build was skipped: Sphinx missing)" % out)
        sys.exit(77)
    pages = {}
    for d, _, files in os.walk(out):
        for f in files:
            if f.endswith(".html"):
                p = os.path.normpath(os.path.join(d, f))
                parser = Links()
                with open(p, encoding="utf-8") as fh:
                    parser.feed(fh.read())
                pages[p] = parser
    if not pages:
        fail("no HTML pages under " + out)
    bad, checked = [], 0
    for page, parser in pages.items():
        if page.startswith(os.path.join(os.path.normpath(out), "_")):
            continue  # Sphinx's own _static, _sources
        for link in parser.links:
            u = urllib.parse.urlsplit(link)
            if u.scheme in ("http", "https", "mailto"):
                continue
            if u.scheme:
                bad.append("%s: %s (not a page of the manual nor a public URL)" % (page, link))
                continue
            target = page if not u.path else os.path.normpath(
                os.path.join(os.path.dirname(page), urllib.parse.unquote(u.path)))
            checked += 1
            if os.path.isdir(target):
                target = os.path.join(target, "index.html")
            if not os.path.exists(target):
                bad.append("%s: %s (no such file)" % (page, link))
            elif u.fragment and target.endswith(".html"):
                if target in pages and urllib.parse.unquote(u.fragment) not in pages[target].ids:
                    bad.append("%s: %s (no such anchor)" % (page, link))
    if bad:
        fail("%d broken internal links:\n  " % len(bad) + "\n  ".join(bad))
    print("%d pages, %d internal links, all resolve" % (len(pages), checked))


def generated(binary, table):
    r = subprocess.run([binary, "manual-tables", table], capture_output=True, text=True)
    if r.returncode != 0:
        fail("%s manual-tables %s failed: %s" % (binary, table, r.stderr))
    return r.stdout


def tables(binary, root):
    ref = os.path.join(root, "docs", "reference")
    for t in TABLES:
        path = os.path.join(ref, "generated", t + ".md")
        with open(path, encoding="utf-8") as f:
            if f.read() != generated(binary, t):
                fail("%s differs from `monotower manual-tables %s`: run bash tools/docs.sh" % (path, t))
        with open(os.path.join(ref, INCLUDED_BY[t]), encoding="utf-8") as f:
            if "generated/%s.md" % t not in f.read():
                fail("docs/reference/%s does not include generated/%s.md" % (INCLUDED_BY[t], t))
    print("the generated reference tables match the program (%s)" % ", ".join(TABLES))


def commands(binary):
    text = generated(binary, "commands")
    return [m.group(1).strip() for m in re.finditer(r"^## `monotower ?(.*)`$", text, re.M)]


def help_(binary, root):
    paths = commands(binary)
    if len(paths) < 10:
        fail("only %d commands found" % len(paths))
    for path in paths:
        r = subprocess.run([binary] + path.split() + ["--help"], capture_output=True, text=True)
        lines = [l for l in r.stdout.splitlines() if l.strip()]
        name = "monotower " + path
        if r.returncode != 0 or len(lines) < 2:
            fail("%s --help failed" % name)
        example, manual = lines[-2], lines[-1]
        if not example.startswith("Example: monotower "):
            fail("%s --help: the line before last is not an example: %r (src/cli/CommandGuide.cpp)" % (name, example))
        if not manual.startswith("Manual: docs/") or not os.path.exists(os.path.join(root, manual[8:])):
            fail("%s --help: %r is not a page of the manual" % (name, manual))
    with open(os.path.join(root, "README.md"), encoding="utf-8") as f:
        readme = f.read()
    missing = sorted({p.split()[0] for p in paths if p} - set(re.findall(r"`monotower ([a-z-]+)", readme)))
    if missing:
        fail("README's command list lacks: " + ", ".join(missing))
    print("%d commands: every --help ends with an example and an existing manual page; README lists each"
          % len(paths))


def pages(root):
    with open(os.path.join(root, "README.md"), encoding="utf-8") as f:
        n = len(f.read().splitlines())
    if n > 250:
        fail("README.md has %d lines (at most 250: the rest belongs in docs/)" % n)
    files = [os.path.join(root, "README.md")]
    for d, _, fs in os.walk(os.path.join(root, "docs")):
        files += [os.path.join(d, f) for f in fs if f.endswith(".md")]
    word = re.compile(r"\b(issues? \d+|sessions?)\b", re.I)
    bad = []
    for p in files:
        with open(p, encoding="utf-8") as f:
            for i, line in enumerate(f, 1):
                if word.search(line):
                    bad.append("%s:%d: %s" % (os.path.relpath(p, root), i, line.strip()[:100]))
    if bad:
        fail("pages speak of issues or sessions (the history belongs in CHANGELOG.md):\n  " + "\n  ".join(bad))
    print("README.md: %d lines; %d pages, none speaks of issues or sessions" % (n, len(files)))


def main(argv):
    modes = {"sphinx": (sphinx, 2), "links": (links, 1), "tables": (tables, 2), "help": (help_, 2),
             "pages": (pages, 1)}
    if len(argv) < 2 or argv[1] not in modes or len(argv) != 2 + modes[argv[1]][1]:
        print(__doc__, file=sys.stderr)
        return 2
    modes[argv[1]][0](*argv[2:])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
