# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Every name docs/architecture.md quotes in backticks exists in the tree.

A quoted span is checked when it looks like code: a module name
(``Slicemap::X``, a NAME of some vtk.module), a VTK shader tag (``VTK::...``,
found as written in the sources), a file or folder path (with a ``/`` or a
source file's extension; ``*`` globs), or an identifier expression (CamelCase
or snake_case names joined by ``::`` or ``.``, call parentheses allowed),
each of whose names must occur as a word in the sources; ``Class::Member``
with a ``Class.h`` in the tree must name a member found in that class's own
files, ``module.name`` with a ``module.py`` one found in that file. Spans
with spaces (commands, declarations), bare file extensions and the sample
files of examples (``out.vti``) are prose, not names.

    SLICEMAP_SOURCE_DIR=. python3 Testing/Documentation/TestSlicemapDocumentedNames.py
"""

import fnmatch
import os
import re
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.environ.get("SLICEMAP_SOURCE_DIR", os.path.join(HERE, "..", ".."))
DOCS = [os.path.join("docs", "architecture.md")]
# Where names are looked up: the code and build files, not the prose.
CODE_EXTENSIONS = (
    ".h",
    ".cxx",
    ".py",
    ".glsl",
    ".cmake",
    ".in",
    ".xml",
    ".sh",
    ".toml",
    ".module",
    ".plugin",
)
CODE_NAMES = ("CMakeLists.txt", "slicemap-command")
SOURCE_EXTENSIONS = CODE_EXTENSIONS + (".md", ".txt", ".png")
SAMPLE_EXTENSIONS = (
    ".vti",
    ".vtk",
    ".vtu",
    ".vtm",
    ".vdb",
    ".stl",
    ".ply",
    ".off",
    ".obj",
    ".mhd",
    ".zraw",
    ".raw",
    ".nii",
    ".nrrd",
)
# The doc's stand-ins for "any shader": glsl/vtkSlicemapX.glsl becomes vtkSlicemapX.h.
PLACEHOLDERS = {"glsl/vtkSlicemapX.glsl", "vtkSlicemapX.h"}
IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*$")


def tree_files(root):
    """The tree's files (relative paths), without build folders and hidden ones."""
    found = []
    for folder, subfolders, files in os.walk(root):
        subfolders[:] = [
            d
            for d in subfolders
            if not d.startswith(".")
            and not os.path.exists(os.path.join(folder, d, "CMakeCache.txt"))
        ]
        found.extend(os.path.relpath(os.path.join(folder, f), root) for f in files)
    return sorted(found)


def quoted_spans(text):
    """The inline code spans of a Markdown text (fenced blocks left out)."""
    text = re.sub(r"^```.*?^```", "", text, flags=re.DOTALL | re.MULTILINE)
    return re.findall(r"`([^`\n]+?)`", text.replace("`\n", "` ").replace("\n", " "))


class Tree:
    def __init__(self, root):
        self.root = root
        self.files = tree_files(root)
        self.folders = {os.path.dirname(f) for f in self.files}
        for folder in list(self.folders):
            while folder:
                folder = os.path.dirname(folder)
                self.folders.add(folder)
        self.code = {}
        for f in self.files:
            if f.endswith(CODE_EXTENSIONS) or os.path.basename(f) in CODE_NAMES:
                with open(os.path.join(root, f), encoding="utf-8", errors="replace") as src:
                    self.code[f] = src.read()
        self.words = set()
        for text in self.code.values():
            self.words.update(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", text))
        self.modules = set()
        for f in self.files:
            if os.path.basename(f) == "vtk.module":
                match = re.search(r"^NAME\s+(\S+)", self.code[f], re.MULTILINE)
                self.modules.add(match.group(1))

    def path_exists(self, path):
        """A file or folder of the tree: by its path from the top, or as the end
        of one (glsl/vtkSlicemapCount.glsl, vtkSlicemapGrid.h)."""
        path = path.rstrip("/")
        candidates = self.files + sorted(self.folders)
        return any(
            fnmatch.fnmatchcase(c, path) or fnmatch.fnmatchcase(c, "*/" + path) for c in candidates
        )

    def member_exists(self, owner, member, files):
        """`member` in the files of `owner` (a class: owner.h and owner*.cxx; a
        Python module: owner.py) when the tree has them; else anywhere."""
        own = [
            text
            for f, text in self.code.items()
            if re.fullmatch(re.escape(owner) + files, os.path.basename(f))
        ]
        if not own:
            return member in self.words
        return any(re.search(r"\b" + re.escape(member) + r"\b", text) for text in own)


def problem(tree, span):
    """Why `span` names nothing in the tree (None when it does or is not a name)."""
    if " " in span or span.startswith(".") or span in PLACEHOLDERS:
        return None
    if span.startswith("Slicemap::"):
        return None if span in tree.modules else "no vtk.module is named so"
    if span.startswith("VTK::"):
        found = any(span in text for text in tree.code.values())
        return None if found else "no source has this tag"
    if "/" in span or span.endswith(SOURCE_EXTENSIONS):
        return None if tree.path_exists(span) else "no such file or folder"
    if span.endswith(SAMPLE_EXTENSIONS):
        return None
    return identifier_problem(tree, span)


def identifier_problem(tree, span):
    """Why the identifier expression `span` names nothing in the tree (None
    when it does or is not an identifier expression)."""
    expression = re.sub(r"\(.*\)$", "", span)
    parts = re.split(r"::|\.", expression)
    if not all(IDENTIFIER.match(p) for p in parts):
        return None
    missing = [p for p in parts if p not in tree.words]
    if missing:
        return "not in the sources: " + ", ".join(missing)
    if "::" in expression:
        owner, member = expression.split("::")[-2:]
        if not tree.member_exists(owner, member, r"(\.h|[A-Za-z]*\.cxx)"):
            return f"{owner}'s files have no {member}"
    for owner, member in zip(parts, parts[1:]):
        if "." in expression and not tree.member_exists(owner, member, r"\.py"):
            return f"{owner}.py has no {member}"
    return None


class TestDocumentedNames(unittest.TestCase):
    def test_quoted_names_exist(self):
        tree = Tree(SOURCE)
        for doc in DOCS:
            with open(os.path.join(SOURCE, doc), encoding="utf-8") as f:
                spans = quoted_spans(f.read())
            self.assertGreater(len(spans), 50, f"{doc}: too few quoted names to be the document")
            problems = sorted({f"`{s}`: {why}" for s in spans for why in [problem(tree, s)] if why})
            self.assertEqual(problems, [], f"{doc} quotes names that are not in the tree")


if __name__ == "__main__":
    unittest.main()
