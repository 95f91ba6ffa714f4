# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""README.md, CONTRIBUTING.md and the user guide (docs/*.md) stay true: their
fenced blocks run as a new user would run them.

The rule, page by page and block by block (a block's *marker* is an HTML
comment, invisible on GitHub, on the last non-blank line before its opening
fence):

- ``sh`` (``bash``, ``shell``) blocks run in bash (``-e -o pipefail``) and
  ``python`` blocks in Debian's /usr/bin/python3, each in a fresh temporary
  folder holding the test meshes under their README names (``bunny00.off``,
  ``lion.off``, ...), with ``slicemap`` on PATH (this build's package),
  ``build/Data`` the build tree's test data and ``Examples`` the source tree's.
  A block fails the test when it exits non-zero.
- ``<!-- readme-test: skip REASON -->`` skips a block; REASON is required and
  printed (set-up commands, long benchmarks, what another test runs).
- ``<!-- readme-test: excerpt PATH -->``: the block's lines must appear, in
  order, in the source file PATH (the README's CMake snippet is the example's
  own CMakeLists.txt).
- A block without an info string is the command synopsis: every ``--option``
  in it must be in the ``--help`` of the ``slicemap`` subcommand its line
  names.
- ``<!-- readme-test: expect KEY=VALUE -->`` (or ``KEY~VALUE``) on the first
  non-blank line after a block: the last JSON object the block prints must
  have KEY equal to VALUE (``~``: equal to the digits VALUE is written with,
  i.e. within half a unit of its last digit), and VALUE must be quoted in the
  page within 15 lines of the block (thousands separators allowed), so the
  prose cannot drift from what the command gives. An expect marker that does
  not follow a block fails the test.
- Any other block (an info string not listed, no marker) fails the test:
  say how it is to be checked.
"""

import json
import os
import re
import subprocess
import sys
import tempfile
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.normpath(os.path.join(HERE, "..", "..", "..", ".."))
# SLICEMAP_README: check this one page instead of README.md, CONTRIBUTING.md and docs/*.md
# (for tests of the test).
README = os.environ.get("SLICEMAP_README", "")
DATA = os.environ.get("SLICEMAP_TEST_DATA", "")
SHELLS = ("sh", "bash", "shell")
MARKER = re.compile(r"<!--\s*readme-test:\s*(\w[\w-]*)\s*(.*?)\s*-->")
NEARBY = 15


def pages():
    """The pages whose blocks are checked: README.md, CONTRIBUTING.md, then docs/*.md."""
    if README:
        return [README]
    docs = os.path.join(SOURCE, "docs")
    return [os.path.join(SOURCE, name) for name in ("README.md", "CONTRIBUTING.md")] + sorted(
        os.path.join(docs, name) for name in os.listdir(docs) if name.endswith(".md")
    )


class Block:
    def __init__(self, info, lines, start, marker, expects, page="README.md", expect_lines=()):
        self.info, self.lines, self.start = info, lines, start
        self.marker, self.expects, self.page = marker, expects, page
        self.expect_lines = list(expect_lines)  # the expect markers' line numbers (from 1)

    @property
    def text(self):
        return "\n".join(self.lines) + "\n"

    def __str__(self):
        return f"{self.page}:{self.start} ```{self.info}"


def _marker(line):
    """A marker line's (kind, argument); None for any other line (prose that quotes one too)."""
    match = MARKER.fullmatch(line.strip())
    return (match.group(1), match.group(2)) if match else None


def parse(lines, page="README.md"):
    """The fenced blocks of a page's `lines`, with their markers and expectations."""
    blocks, i = [], 0
    while i < len(lines):
        fence = re.match(r"^(```+)\s*(\S*)", lines[i])
        if not fence:
            i += 1
            continue
        start, end = i, i + 1
        while end < len(lines) and not lines[end].startswith(fence.group(1)):
            end += 1
        before = next((lines[j] for j in range(start - 1, -1, -1) if lines[j].strip()), "")
        marker = _marker(before)
        if marker and marker[0] == "expect":  # the block before's, not this one's
            marker = None
        expects, expect_lines, j = [], [], end + 1
        while j < len(lines):
            after = _marker(lines[j])
            if after and after[0] == "expect":
                expects.append(after[1])
                expect_lines.append(j + 1)
            elif lines[j].strip():
                break
            j += 1
        blocks.append(
            Block(
                fence.group(2).lower(),
                lines[start + 1 : end],
                start + 1,
                marker,
                expects,
                page,
                expect_lines,
            )
        )
        i = end + 1
    return blocks


def orphan_expects(lines, blocks):
    """Line numbers (from 1) of the expect markers that follow no block."""
    attached = {n for block in blocks for n in block.expect_lines}
    return [
        i + 1
        for i, line in enumerate(lines)
        if (_marker(line) or ("",))[0] == "expect" and i + 1 not in attached
    ]


def _numbers_near(lines, start, end, span):
    """The page's text within `span` lines of the lines `start` to `end`, thousands
    separators removed."""
    text = "\n".join(lines[max(0, start - span) : end + span])
    return re.sub(r"(?<=\d)[,\u202f\u2009 ](?=\d{3}\b)", "", text)


def check_expect(expect, result, prose):
    """A failure message for one `KEY=VALUE` / `KEY~VALUE` against the
    block's last JSON `result`, or None."""
    match = re.fullmatch(r"([\w.]+)\s*([=~])\s*(\S+)", expect)
    if not match:
        return f"cannot read the expectation {expect!r} (KEY=VALUE or KEY~VALUE)"
    key, how, written = match.groups()
    if not re.search(r"(?<![\d.])" + re.escape(written) + r"(?![\d])", prose):
        return f"{written} (expected {key}) is not quoted in the page next to the block"
    value = result
    for part in key.split("."):
        if not isinstance(value, dict) or part not in value:
            return f"the block's JSON has no {key}: {result}"
        value = value[part]
    if how == "=":
        ok = str(value) == written or (isinstance(value, (int, float)) and float(written) == value)
    else:
        digits = written.split(".")[1] if "." in written else ""
        exponent = re.search(r"e([+-]?\d+)$", written)
        unit = 10.0 ** (
            -len(re.sub(r"e.*", "", digits)) + (int(exponent.group(1)) if exponent else 0)
        )
        ok = abs(float(value) - float(written)) <= 0.5 * unit * (1 + 1e-9)
    return None if ok else f"{key} is {value}, the page says {written}"


def last_json(stdout):
    for line in reversed(stdout.strip().splitlines()):
        try:
            value = json.loads(line)
        except ValueError:
            continue
        if isinstance(value, dict):
            return value
    return None


class TestReadme(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.pages = {}
        for path in pages():
            with open(path, encoding="utf-8") as f:
                lines = f.read().splitlines()
            name = os.path.relpath(path, SOURCE) if not README else os.path.basename(path)
            cls.pages[name] = (lines, parse(lines, name))
        cls.tmp = tempfile.TemporaryDirectory(prefix="slicemap-readme-")
        cls.bin = os.path.join(cls.tmp.name, "bin")
        os.makedirs(cls.bin)
        with open(os.path.join(cls.bin, "slicemap"), "w") as f:
            f.write(f'#!/bin/sh\nexec "{sys.executable}" -m slicemap "$@"\n')
        os.chmod(os.path.join(cls.bin, "slicemap"), 0o755)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def _folder(self):
        """A fresh folder as a new user's, with the test meshes under their names."""
        folder = tempfile.mkdtemp(dir=self.tmp.name)
        meshes = os.path.join(DATA, "meshes")
        for name in os.listdir(meshes):
            os.symlink(os.path.join(meshes, name), os.path.join(folder, name))
        os.makedirs(os.path.join(folder, "build"))
        os.symlink(DATA, os.path.join(folder, "build", "Data"))
        os.symlink(os.path.join(SOURCE, "Examples"), os.path.join(folder, "Examples"))
        return folder

    def _run(self, block):
        folder = self._folder()
        env = dict(os.environ, PATH=self.bin + os.pathsep + os.environ.get("PATH", ""))
        if block.info in SHELLS:
            command = ["bash", "-e", "-o", "pipefail", "-c", block.text]
        else:
            with open(os.path.join(folder, "readme_block.py"), "w") as f:
                f.write(block.text)
            command = ["/usr/bin/python3", "readme_block.py"]
        t0 = time.perf_counter()
        run = subprocess.run(
            command, cwd=folder, env=env, capture_output=True, text=True, timeout=600
        )
        print(f"{block}: ran in {time.perf_counter() - t0:.1f} s, exit status {run.returncode}")
        self.assertEqual(
            run.returncode,
            0,
            f"{block} failed:\n{block.text}\nstdout:\n"
            f"{run.stdout[-3000:]}\nstderr:\n{run.stderr[-3000:]}",
        )
        self.assertNotIn("Traceback", run.stderr, f"{block}")
        if block.expects:
            result = last_json(run.stdout)
            self.assertIsNotNone(result, f"{block} printed no JSON to check:\n{run.stdout}")
            prose = _numbers_near(
                self.pages[block.page][0], block.start, block.start + len(block.lines), NEARBY
            )
            for expect in block.expects:
                failure = check_expect(expect, result, prose)
                self.assertIsNone(failure, f"{block}: {failure}")

    def _excerpt(self, block, path):
        with open(os.path.join(SOURCE, path), encoding="utf-8") as f:
            source = [line.strip() for line in f.read().splitlines()]
        at = 0
        for line in (line.strip() for line in block.lines if line.strip()):
            self.assertIn(line, source[at:], f"{block}: {line!r} is not in {path} (in order)")
            at = source.index(line, at) + 1

    def _synopsis(self, block):
        helps = {}
        for line in block.lines:
            command = re.match(r"\s*slicemap\s+(\w+)", line)
            if command:
                name = command.group(1)
                if name not in helps:
                    run = subprocess.run(
                        [sys.executable, "-m", "slicemap", name, "--help"],
                        capture_output=True,
                        text=True,
                        timeout=120,
                    )
                    self.assertEqual(run.returncode, 0, run.stderr)
                    helps[name] = run.stdout
            self.assertTrue(helps, f"{block}: a synopsis line before any 'slicemap COMMAND'")
            for option in re.findall(r"(?<![\w-])--?[a-z][\w-]*", line):
                self.assertRegex(
                    helps[name],
                    r"(?<![\w-])" + re.escape(option) + r"\b",
                    f"{block}: {option} is not an option of slicemap {name}",
                )

    def _check(self, block):
        """Check one block by the rule of its marker or info string; its kind."""
        kind, argument = block.marker or (None, "")
        if kind == "skip":
            self.assertTrue(argument, f"{block}: a skip marker needs its reason")
            self.assertFalse(block.expects, f"{block}: a skipped block checks nothing")
            print(f"{block}: skipped ({argument})")
        elif kind == "excerpt":
            self._excerpt(block, argument)
        elif kind is not None:
            self.fail(f"{block}: unknown marker readme-test: {kind}")
        elif block.info == "" and any("slicemap " in line for line in block.lines):
            self._synopsis(block)
            kind = "synopsis"
        elif block.info in SHELLS or block.info == "python":
            self._run(block)
            kind = "run"
        else:
            self.fail(
                f"{block}: no rule for this block: run it (```sh, ```python), or mark "
                "it <!-- readme-test: skip REASON --> or <!-- readme-test: excerpt PATH -->"
            )
        return kind

    def test_every_block(self):
        self.assertTrue(
            DATA and os.path.isdir(os.path.join(DATA, "meshes")),
            "SLICEMAP_TEST_DATA/meshes is missing",
        )
        counts = {}
        for name, (lines, blocks) in self.pages.items():
            with self.subTest(page=name):
                self.assertEqual(
                    orphan_expects(lines, blocks),
                    [],
                    f"{name}: expect markers (lines) that follow no block",
                )
            for block in blocks:
                with self.subTest(block=str(block)):
                    kind = self._check(block)
                    counts[kind] = counts.get(kind, 0) + 1
        print(f"blocks of {len(self.pages)} pages:", counts)
        if not README:
            self.assertGreaterEqual(counts.get("run", 0), 11, counts)


class TestRules(unittest.TestCase):
    """The parser and the expectations, on a small README of their own."""

    def test_parse_and_expect(self):
        text = (
            "intro 1,795,080 voxels and volume 0.0123\n"
            "<!-- readme-test: skip installs packages -->\n\n"
            "```sh\nscripts/setup.sh\n```\n"
            "```sh\nslicemap voxelize\n```\n"
            "<!-- readme-test: expect occupied_voxels=1795080 -->\n"
            "<!-- readme-test: expect volume~0.0123 -->\n"
        )
        blocks = parse(text.splitlines())
        self.assertEqual(
            [(b.info, b.marker, b.expects) for b in blocks],
            [
                ("sh", ("skip", "installs packages"), []),
                ("sh", None, ["occupied_voxels=1795080", "volume~0.0123"]),
            ],
        )
        prose = _numbers_near(text.splitlines(), 5, 6, NEARBY)
        self.assertIsNone(
            check_expect("occupied_voxels=1795080", {"occupied_voxels": 1795080}, prose)
        )
        self.assertIsNone(check_expect("volume~0.0123", {"volume": 0.01234}, prose))
        self.assertIn("page says", check_expect("volume~0.0123", {"volume": 0.01236}, prose))
        self.assertIn("not quoted", check_expect("volume~0.0124", {"volume": 0.0124}, prose))
        self.assertEqual(orphan_expects(text.splitlines(), blocks), [])
        stray = "<!-- readme-test: expect voxels=1 -->\n```sh\ntrue\n```\n"
        self.assertEqual(orphan_expects(stray.splitlines(), parse(stray.splitlines())), [1])


if __name__ == "__main__":
    unittest.main(verbosity=2)
