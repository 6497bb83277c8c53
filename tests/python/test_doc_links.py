"""Every relative link of every tracked Markdown file resolves inside the repository.

For each `*.md` that git tracks, every inline link or image `[text](target)` /
`![alt](target)`, every reference definition `[label]: target` and every HTML
`<img src="...">` / `<a href="...">` whose target is not a URL (no `scheme:`) must name a
path that, resolved against the Markdown file's directory (or the repository root for a
leading `/`), stays inside the repository and is tracked by git (a file, or a directory
holding tracked files). A `#fragment` must be an anchor of the target Markdown file (of the
file itself for `#fragment` alone): a heading's slug by GitHub's rules (lowercase, inline
markup dropped, punctuation other than `-` and `_` dropped, each space a `-`, repeated
slugs numbered `-1`, `-2`, ...) or an explicit `<a name>`/`id`. Code blocks and code spans
are not links. No network.

The checker is a function of the file texts and the tracked paths so that its own tests
below can give it broken links and anchors and see it fail."""

import re
import subprocess
import unicodedata
from pathlib import Path, PurePosixPath
from urllib.parse import unquote

ROOT = Path(__file__).resolve().parents[2]

FENCE = re.compile(r"^ {0,3}(`{3,}|~{3,})")
CODE_SPAN = re.compile(r"(`+)(?:.+?)\1", re.S)
# [text](target "title") and ![alt](target); the text may hold one level of brackets
# (an image inside a link).
INLINE_LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\[\]]*\])*\]\(\s*(<[^>]*>|[^)\s]*)(?:\s+(?:\"[^\"]*\"|'[^']*'))?\s*\)")
REFERENCE_DEF = re.compile(r"^ {0,3}\[[^\]]+\]:\s*(<[^>]*>|\S+)", re.M)
HTML_TARGET = re.compile(r"<(?:img|a|source)\b[^>]*?\b(?:src|href)\s*=\s*(\"[^\"]*\"|'[^']*')", re.I)
HTML_ANCHOR = re.compile(r"<a\b[^>]*?\b(?:name|id)\s*=\s*(\"[^\"]*\"|'[^']*')", re.I)
HEADING = re.compile(r"^ {0,3}(#{1,6})\s+(.*?)\s*#*\s*$")
SCHEME = re.compile(r"^[a-zA-Z][a-zA-Z0-9+.-]*:")
LINE_ANCHOR = re.compile(r"^L(\d+)(?:-L(\d+))?$")


def strip_code(text):
    """The text with fenced code blocks blanked and code spans replaced by a space (line
    numbers kept), so that nothing inside code is taken for a link."""
    out, fence = [], None
    for line in text.split("\n"):
        m = FENCE.match(line)
        if fence is None and m:
            fence = m.group(1)[0] * len(m.group(1))
            out.append("")
        elif fence is not None:
            if line.strip().startswith(fence) and set(line.strip()) <= {fence[0]}:
                fence = None
            out.append("")
        else:
            out.append(line)
    return CODE_SPAN.sub(lambda m: "\n" * m.group(0).count("\n") or " ", "\n".join(out))


def heading_text(raw):
    """A heading's visible text: links by their text, images by their alt text, code spans
    by their content, emphasis markers and HTML tags dropped."""
    t = re.sub(r"!?\[((?:[^\[\]]|\[[^\[\]]*\])*)\]\([^)]*\)", r"\1", raw)
    t = re.sub(r"(`+)(.+?)\1", r"\2", t)
    t = re.sub(r"<[^>]+>", "", t)
    t = re.sub(r"(\*+|(?<![\w])_+|_+(?![\w]))", "", t)
    return t


def github_slug(raw_heading):
    """GitHub's anchor of a heading (github-slugger): lowercase; every character that is not
    a letter, a digit, a combining mark, a space, '-' or '_' dropped; spaces to '-'."""
    kept = []
    for ch in heading_text(raw_heading).strip().lower():
        cat = unicodedata.category(ch)
        if ch in " -_" or cat[0] in "LN" or cat[0] == "M":
            kept.append(ch)
    return "".join(kept).replace(" ", "-")


def anchors_of(text):
    """Every anchor a Markdown text defines: heading slugs (repeats numbered) and explicit
    HTML anchors."""
    anchors, seen = set(), {}
    for line in strip_code(text).split("\n"):
        m = HEADING.match(line)
        if m:
            slug = github_slug(m.group(2))
            n = seen.get(slug, 0)
            seen[slug] = n + 1
            anchors.add(slug if n == 0 else f"{slug}-{n}")
    for m in HTML_ANCHOR.finditer(text):
        anchors.add(m.group(1)[1:-1])
    return anchors


def link_targets(text):
    """(line number, target) of every link, image and reference definition outside code."""
    body = strip_code(text)
    found = []
    for pattern in (INLINE_LINK, REFERENCE_DEF, HTML_TARGET):
        for m in pattern.finditer(body):
            target = m.group(1)
            if target[:1] in "<\"'" and target[-1:] in ">\"'":
                target = target[1:-1]
            found.append((body.count("\n", 0, m.start()) + 1, target.strip()))
    return sorted(found)


def check_links(texts, tracked):
    """Problems of the links in `texts` ({posix path of an .md file: its text}) against the
    set of tracked posix paths; an empty list when every link resolves."""
    tracked = set(tracked)
    dirs = {str(p) for f in tracked for p in PurePosixPath(f).parents if str(p) != "."}
    anchor_cache = {}

    def anchors(path):
        if path not in anchor_cache:
            anchor_cache[path] = anchors_of(texts[path] if path in texts else (ROOT / path).read_text())
        return anchor_cache[path]

    problems = []
    for md, text in sorted(texts.items()):
        for line, target in link_targets(text):
            where = f"{md}:{line}: ({target})"
            if not target or SCHEME.match(target) or target.startswith("//"):
                continue  # a URL (or an empty target, which Markdown renders as text)
            path_part, _, fragment = target.partition("#")
            path_part = unquote(path_part.split("?", 1)[0])
            if path_part:
                base = PurePosixPath("/") if path_part.startswith("/") else PurePosixPath("/", md).parent
                parts = []
                for part in (base / path_part).parts[1:]:
                    if part == "..":
                        if not parts:
                            problems.append(f"{where} leaves the repository")
                            break
                        parts.pop()
                    elif part != ".":
                        parts.append(part)
                else:
                    resolved = "/".join(parts)
                    if resolved not in tracked and resolved not in dirs and resolved != "":
                        problems.append(f"{where} names '{resolved}', which is not a tracked file or directory")
                        continue
                    if fragment:
                        problems.extend(check_fragment(where, resolved, fragment, tracked, anchors))
                continue
            if fragment:
                problems.extend(check_fragment(where, md, fragment, tracked, anchors))
    return problems


def check_fragment(where, path, fragment, tracked, anchors):
    fragment = unquote(fragment)
    if path.endswith(".md"):
        if fragment not in anchors(path):
            return [f"{where}: '{path}' has no heading or anchor '#{fragment}'"]
        return []
    m = LINE_ANCHOR.match(fragment)
    if m and path in tracked:
        n_lines = (ROOT / path).read_text(errors="replace").count("\n") + 1
        if all(int(g) <= n_lines for g in m.groups() if g):
            return []
        return [f"{where}: '{path}' has {n_lines} lines, fewer than '#{fragment}' asks for"]
    return [f"{where}: '#{fragment}' on '{path}', which is not Markdown (only #L<n> line anchors are checked there)"]


def tracked_files():
    out = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, check=True, capture_output=True).stdout
    return [p for p in out.decode().split("\0") if p]


def test_every_relative_link_resolves_inside_the_repository():
    tracked = tracked_files()
    markdown = [p for p in tracked if p.endswith(".md") and (ROOT / p).is_file()]
    assert "README.md" in markdown, "git ls-files found no README.md: is this the repository root?"
    texts = {p: (ROOT / p).read_text() for p in markdown}
    n_links = sum(len(link_targets(t)) for t in texts.values())
    assert n_links > 0, "no link found in any Markdown file: the link pattern is broken"
    problems = check_links(texts, tracked)
    assert not problems, f"{len(problems)} broken link(s):\n" + "\n".join(problems)


# ---- the checker's own tests: it must see what is broken ----------------------------------


def test_github_slugs():
    cases = {
        "The two commands": "the-two-commands",
        "Sampling rate and coupling": "sampling-rate-and-coupling",
        "Robustness: what is guaranteed and how it is tested": "robustness-what-is-guaranteed-and-how-it-is-tested",
        "Dispersion campaigns (Monte Carlo and sweeps)": "dispersion-campaigns-monte-carlo-and-sweeps",
        "libcosim (Open Simulation Platform; `pip install libcosimpy==0.0.6`, ships its native library)": "libcosim-open-simulation-platform-pip-install-libcosimpy006-ships-its-native-library",
        "Engines: fmpy and rust": "engines-fmpy-and-rust",
        "fmpy's SSP runner (Jacobi, so at 10 ms)": "fmpys-ssp-runner-jacobi-so-at-10-ms",
        "`v_ned_m_s` and **bold** [a link](x.md)": "v_ned_m_s-and-bold-a-link",
        "A - B": "a---b",
    }
    assert {h: github_slug(h) for h in cases} == cases


def test_repeated_headings_are_numbered_and_code_is_not_a_heading():
    text = "# Notes\n\n## Notes\n\n```sh\n# not a heading\n```\n\n## Notes\n"
    assert anchors_of(text) == {"notes", "notes-1", "notes-2"}


def test_the_checker_reports_broken_links_and_anchors():
    texts = {
        "README.md": (
            "[ok](docs/a.md) [ok anchor](docs/a.md#second-part) [self](#top) ![img](docs/img/x.png)\n"
            "[missing file](docs/missing.md)\n"
            "[bad anchor](docs/a.md#no-such-heading)\n"
            "[outside](../shared/paper.md)\n"
            "[url](https://example.org/x) `[in code](nowhere.md)`\n"
            "```\n[in a block](nowhere.md)\n```\n"
            '<img src="docs/img/gone.png">\n'
            "[ref]: docs/gone.md\n"
            "# Top\n"
        ),
        "docs/a.md": "# A\n\n## Second part\n\n[up](../README.md#top) [dir](img) [bad up](../README.md#nope)\n",
    }
    tracked = ["README.md", "docs/a.md", "docs/img/x.png"]
    problems = check_links(texts, tracked)
    joined = "\n".join(problems)
    assert len(problems) == 6, joined
    for needle in (
        "README.md:2: (docs/missing.md)",
        "README.md:3: (docs/a.md#no-such-heading)",
        "README.md:4: (../shared/paper.md) leaves the repository",
        "README.md:9: (docs/img/gone.png)",
        "README.md:10: (docs/gone.md)",
        "docs/a.md:5: (../README.md#nope)",
    ):
        assert needle in joined, (needle, joined)
    # The same files with the broken links removed pass.
    texts["README.md"] = "\n".join(texts["README.md"].split("\n")[:1] + ["# Top", ""])
    texts["docs/a.md"] = texts["docs/a.md"].replace(" [bad up](../README.md#nope)", "")
    assert check_links(texts, tracked) == []
