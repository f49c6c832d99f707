#!/usr/bin/env python3
"""The extractor (doc_blocks.py) against small documents whose verdict is known:
it must pass the right ones and fail each kind of wrong one, else the docs.*
cases could pass on documents that lie.

Usage: test_doc_blocks.py DOC_BLOCKS SOURCE_DIR BUILD_DIR
"""
import os
import subprocess
import sys
import tempfile

tool, source, build = sys.argv[1:4]

F = "```"
CASES = [
    # (name, document, expected exit status, a line the report must contain)
    ("right output", f"<!-- test -->\n{F}\n$ printf 'a\\nb\\n'\na\nb\n{F}\n", 0, "1 blocks tested"),
    ("wrong output", f"<!-- test -->\n{F}\n$ printf 'a\\nc\\n'\na\nb\n{F}\n", 1, "expected 'b'"),
    ("output beyond the shown lines", f"<!-- test -->\n{F}\n$ printf 'a\\nb\\n'\na\n{F}\n", 1, "goes on after"),
    ("elided lines", f"<!-- test -->\n{F}\n$ printf 'a\\nb\\nc\\nd\\n'\na\n...\nc\n...\n{F}\n", 0, "0 failures"),
    ("elided lines out of order", f"<!-- test -->\n{F}\n$ printf 'a\\nb\\nc\\n'\n...\nc\n...\nb\n{F}\n", 1, "FAIL"),
    ("unmarked block", f"{F}\n$ true\n{F}\n", 1, "without a marker"),
    ("marked as not tested", f"<!-- not tested: a fragment -->\n{F}\nint x;\n{F}\n", 0, "1 not tested"),
    ("wrong exit status", f"<!-- test -->\n{F}\n$ exit 3\n{F}\n", 1, "exited 3, the document says 0"),
    ("expected exit status", f"<!-- test: status=2 -->\n{F}\n$ echo no >&2; exit 2\nno\n{F}\n", 0, "0 failures"),
    ("ignored time", f'<!-- test: ignore="[0-9.]+ s" -->\n{F}\n$ echo took 0.71 s\ntook 0.08 s\n{F}\n', 0, "0 failures"),
    ("file then use", f"<!-- test: file x.txt -->\n{F}\nhello\n{F}\n<!-- test -->\n{F}\n$ cat x.txt\nhello\n{F}\n", 0,
     "2 blocks tested"),
    ("python output", f"<!-- test: python -->\n{F}python\nprint(6 * 7)\n{F}\n<!-- test: output -->\n{F}\n41\n{F}\n", 1,
     "expected '41'"),
]

failures = 0
with tempfile.TemporaryDirectory() as tmp:
    for name, text, status, needle in CASES:
        doc = os.path.join(tmp, "doc.md")
        with open(doc, "w") as f:
            f.write(text)
        p = subprocess.run([sys.executable, tool, doc, source, build], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        out = p.stdout.decode()
        if p.returncode != status or needle not in out:
            failures += 1
            print("FAIL %s: exit %d (want %d), report:\n%s" % (name, p.returncode, status, out))
        else:
            print("ok   %s" % name)
print("extractor: %d of %d cases as expected" % (len(CASES) - failures, len(CASES)))
sys.exit(1 if failures else 0)
