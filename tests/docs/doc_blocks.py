#!/usr/bin/env python3
"""Runs the fenced blocks of a Markdown document that are marked for testing and
compares what they print with what the document shows (ctest docs.*).

Every fenced block (```) of README.md and docs/*.md carries a marker on the line
before it, an HTML comment (invisible in the rendered page):

  <!-- test -->                a console block: each line `$ COMMAND` runs in bash,
                                the lines under it are its expected output
                                (stdout and stderr together); a command goes on
                                over lines ending in `\` or inside an open '...' 
  <!-- test: run -->           the whole block is a shell script; it must exit 0
                                (its output is not compared)
  <!-- test: python -->        the block is a Python program (Debian's /usr/bin/python3,
                                the build's module on PYTHONPATH); its output is the
                                next block marked `<!-- test: output -->`
  <!-- test: output -->        the expected output of the last python block
  <!-- test: file NAME -->     the block is written to the file NAME (a model, a
                                program), for the blocks below it to use
  <!-- not tested: REASON -->  shown but not run (a fragment, or too slow for ctest:
                                the document then says so next to it)

Options after the kind, `key=value` (a value with spaces in double quotes):
`status=N` every command of the block must exit with N (default 0);
`ignore="REGEX"` the matches are blanked in the expected and the actual lines
(a time such as `0.081 s`); `timeout=S` per command (default 120).

Expected output is compared line by line (trailing blanks ignored). A line `...`
stands for any number of lines, so a block may show the start, the end or pieces
of a long output in order; without `...` the whole output must be what is shown.
A block with no marker is an error: a new block is either tested or says why not.

The blocks of one document run in order, in one temporary directory holding
symbolic links build/, derivations/, examples/, docs/, scripts/ to the tree
(the commands' relative paths are the reader's, at the top of a clone), with the
build directory first on PATH (`bristlebot ...` is the built program).

Usage: doc_blocks.py DOCUMENT SOURCE_DIR BUILD_DIR
"""
import os
import re
import shlex
import subprocess
import sys
import tempfile
import time

MARKER = re.compile(r"^<!--\s*(test|not tested)\s*(?::\s*(.*?))?\s*-->\s*$")
FENCE = re.compile(r"^(\s*)```")


class Block:
    def __init__(self, line, marker, options, text):
        self.line = line        # line number of the opening fence
        self.marker = marker    # ('test', kind, args) or ('not tested', reason) or None
        self.options = options
        self.text = text


def parse_marker(kind, rest):
    """('test', [words], {options}) from a marker's text after `test:`."""
    if kind == "not tested":
        return ("not tested", rest or ""), {}
    words = shlex.split(rest or "")
    args, options = [], {}
    for w in words:
        if "=" in w and re.match(r"^[a-z]+=", w):
            k, v = w.split("=", 1)
            options[k] = v
        else:
            args.append(w)
    return ("test", args), options


def blocks_of(path):
    lines = open(path, encoding="utf-8").read().split("\n")
    blocks, i = [], 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        start = i
        j = i + 1
        while j < len(lines) and not lines[j].strip().startswith("```"):
            j += 1
        body = "\n".join(l[len(m.group(1)):] if l.startswith(m.group(1)) else l for l in lines[i + 1:j])
        k = start - 1
        while k >= 0 and lines[k].strip() == "":
            k -= 1
        marker, options = None, {}
        mm = MARKER.match(lines[k].strip()) if k >= 0 else None
        if mm:
            marker, options = parse_marker(mm.group(1), mm.group(2))
        blocks.append(Block(start + 1, marker, options, body))
        i = j + 1
    return blocks


def complete(command):
    """False while a quote is open (quotes inside a trailing # comment do not count)."""
    try:
        shlex.split(command, comments=True)
        return True
    except ValueError:
        return False


def console_commands(text):
    """[(command, [expected lines])] of a console block."""
    out = []
    for line in text.split("\n"):
        if line.startswith("$ "):
            out.append([line[2:], []])
        elif out:
            if out[-1][1] == [] and out[-1][0].endswith("\\"):
                out[-1][0] = out[-1][0][:-1] + "\n" + line
            elif out[-1][1] == [] and not complete(out[-1][0]):
                out[-1][0] += "\n" + line  # inside a quoted multi-line argument (python3 -c '...')
            else:
                out[-1][1].append(line)
        elif line.strip():
            raise ValueError("a console block must start with `$ COMMAND`, not %r" % line[:60])
    for c in out:
        while c[1] and c[1][-1].strip() == "":
            c[1].pop()
    return out


def matches(expected, actual):
    """None if the actual lines show what the expected ones do, else a reason."""
    segments, current = [], []
    open_start = bool(expected) and expected[0].strip() == "..."
    open_end = bool(expected) and expected[-1].strip() == "..."
    for line in expected:
        if line.strip() == "...":
            if current:
                segments.append(current)
            current = []
        else:
            current.append(line)
    if current:
        segments.append(current)
    if not segments:
        return None if (open_start or open_end or not actual) else "expected no output, got %r" % actual[0]
    pos = 0
    for n, seg in enumerate(segments):
        anchored_start = n == 0 and not open_start
        anchored_end = n == len(segments) - 1 and not open_end
        found = -1
        if anchored_start:
            if actual[:len(seg)] == seg:
                found = 0
        else:
            for p in range(pos, len(actual) - len(seg) + 1):
                if actual[p:p + len(seg)] == seg:
                    found = p
                    if not anchored_end:
                        break
        if found < 0:
            # The first line of this segment that is not where it should be.
            near = pos
            for p in range(pos, len(actual)):
                if actual[p] == seg[0]:
                    near = p
                    break
            for q, want in enumerate(seg):
                got = actual[near + q] if near + q < len(actual) else "<end of output>"
                if got != want:
                    return "expected %r\n      got %r" % (want, got)
            return "expected the lines starting %r in order" % seg[0]
        if anchored_end and found + len(seg) != len(actual):
            return "output goes on after the last line shown: %r" % actual[found + len(seg)]
        pos = found + len(seg)
    return None


def normalize(lines, ignore):
    out = []
    for l in lines:
        l = l.rstrip()
        if ignore:
            l = re.sub(ignore, "<ignored>", l)
        out.append(l)
    return out


def main():
    doc, source, build = sys.argv[1], os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3])
    name = os.path.relpath(doc, source)
    blocks = blocks_of(doc)
    failures, ran, skipped = [], 0, 0
    unmarked = [b for b in blocks if b.marker is None]
    for b in unmarked:
        failures.append("%s:%d: fenced block without a marker (<!-- test ... --> or <!-- not tested: why -->)" % (name, b.line))
    with tempfile.TemporaryDirectory(prefix="doc_blocks.") as tmp:
        for d in ("derivations", "examples", "docs", "scripts", "tests"):
            os.symlink(os.path.join(source, d), os.path.join(tmp, d))
        os.symlink(build, os.path.join(tmp, "build"))
        env = dict(os.environ)
        env["PATH"] = build + os.pathsep + env.get("PATH", "")
        env["PYTHONPATH"] = os.path.join(build, "python")
        env.pop("BRISTLEBOT_DERIVATIONS", None)
        last_python = None
        for b in blocks:
            if b.marker is None or b.marker[0] != "test":
                skipped += b.marker is not None
                continue
            args = b.marker[1]
            kind = args[0] if args else "console"
            status = int(b.options.get("status", "0"))
            ignore = b.options.get("ignore")
            timeout = float(b.options.get("timeout", "120"))
            where = "%s:%d" % (name, b.line)
            t0 = time.monotonic()
            if kind == "file":
                path = os.path.join(tmp, args[1])
                os.makedirs(os.path.dirname(path), exist_ok=True)
                with open(path, "w", encoding="utf-8") as f:
                    f.write(b.text + "\n")
                ran += 1
                continue
            if kind in ("console", "run", "python"):
                if kind == "console":
                    try:
                        commands = console_commands(b.text)
                    except ValueError as e:
                        failures.append("%s: %s" % (where, e))
                        continue
                elif kind == "run":
                    commands = [(b.text, None)]
                else:
                    commands = [(None, None)]
                for command, expected in commands:
                    argv = ["bash", "-c", command] if command is not None else ["/usr/bin/python3", "-c", b.text]
                    try:
                        p = subprocess.run(argv, cwd=tmp, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                           timeout=timeout)
                    except subprocess.TimeoutExpired:
                        failures.append("%s: `%s` ran over %g s" % (where, (command or "python block")[:70], timeout))
                        continue
                    text = p.stdout.decode("utf-8", "replace")
                    shown = (command or "python block").split("\n")[0][:90]
                    if p.returncode != status:
                        failures.append("%s: `%s` exited %d, the document says %d; its output ends:\n%s"
                                        % (where, shown, p.returncode, status, "\n".join(text.rstrip().split("\n")[-6:])))
                        continue
                    if kind == "python":
                        last_python = (where, text)
                    elif expected is not None:
                        why = matches(normalize(expected, ignore), normalize(text.rstrip("\n").split("\n") if text.strip() else [], ignore))
                        if why:
                            failures.append("%s: `%s` prints what the document does not show:\n      %s" % (where, shown, why))
                print("%s: ran `%s` (%.1f s)" % (where, shown, time.monotonic() - t0))
                ran += 1
                continue
            if kind == "output":
                if last_python is None:
                    failures.append("%s: an output block with no python block above it" % where)
                    continue
                actual = last_python[1].rstrip("\n").split("\n")
                why = matches(normalize(b.text.rstrip("\n").split("\n"), ignore), normalize(actual, ignore))
                if why:
                    failures.append("%s: the python block at %s prints what the document does not show:\n      %s"
                                    % (where, last_python[0], why))
                last_python = None
                ran += 1
                continue
            failures.append("%s: unknown marker kind %r" % (where, kind))
    for f in failures:
        print("FAIL " + f)
    print("%s: %d blocks tested, %d not tested (marked), %d failures" % (name, ran, skipped, len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
