#!/usr/bin/env python3
"""Checks the documentation against the repository (ctest: doc_references).

  check_docs.py SOURCE_DIR [SPACECURVE_CLI]

1. Every file a doc names exists: README.md, docs/*.md, BENCHMARKS.md, samples/**/README.md. A Markdown link
   must resolve from the doc's folder. A `code span` or a word of a fenced code block that looks like a path
   (it starts with a top-level folder of the repository, or it is a bare source file name such as
   `planner.h`); it is looked up relative to the repository root and to the doc's folder (bare names
   anywhere in the tree). Build outputs (build/...), absolute paths and URLs are not checked.
2. README.md is under 150 lines.
3. The README's C++ example is samples/00_quick_start.cpp, verbatim (that file is built and run by ctest).
4. No project file mentions the workspace's external design file or ../shared, except tests and the benchmark
   programs and scripts that read data from there (ALLOWED_SHARED below); the contracts live in docs/design.md.
5. With SPACECURVE_CLI: every long option of every command's --help appears in docs/cli.md.
Prints one line per problem and exits 1 when there is any.
"""
import os
import re
import subprocess
import sys

# The external design file of the workspace, spelt in two parts so that this checker does not name it itself;
# its contracts are in docs/design.md, docs/pose_csv.md and docs/report.md.
EXTERNAL_DESIGN = "DESIGN" + ".md"

SKIP_DIRS = {".git", "build", "build-asan", "out"}
SOURCE_EXTENSIONS = (".h", ".hpp", ".cpp", ".py", ".sh", ".md", ".cmake", ".in", ".json", ".yaml", ".tsv")
# Files that may name ../shared: the tests and benchmarks that read their data from it.
ALLOWED_SHARED = ("tests/", "tools/bench/", "scripts/fuzz.sh", "scripts/osd_score.sh", "CMakeLists.txt",
                  "samples/CMakeLists.txt")


def repo_files(root):
    for dirpath, dirnames, filenames in os.walk(root):
        dirnames[:] = [d for d in dirnames if d not in SKIP_DIRS and not d.startswith("build")]
        for name in filenames:
            yield os.path.relpath(os.path.join(dirpath, name), root)


def docs(root):
    names = ["README.md", "BENCHMARKS.md"]
    names += sorted(os.path.join("docs", n) for n in os.listdir(os.path.join(root, "docs")) if n.endswith(".md"))
    names += sorted(f for f in repo_files(root) if f.startswith("samples" + os.sep) and f.endswith("README.md"))
    return names


def candidates(text, top_dirs):
    """(line number, name) of every path-like name in a Markdown text."""
    fenced = False
    for number, line in enumerate(text.split("\n"), 1):
        if line.lstrip().startswith("```"):
            fenced = not fenced
            continue
        names = []
        if fenced:
            names += re.split(r"[\s'\"=(),;]+", line)
        else:
            for link in re.findall(r"\]\(([^)\s]+)\)", line):
                if "://" not in link and not link.startswith("#"):
                    yield number, "link:" + link.split("#", 1)[0]
            names += re.findall(r"`([^`]+)`", line)
        for name in names:
            name = name.strip().rstrip(".:,;")
            name = name.split("#", 1)[0]
            if name.startswith("./"):
                name = name[2:]
            if not name or re.search(r"[\s<>{}*$|\\]", name) or "://" in name or name.startswith("/"):
                continue
            first = name.split("/", 1)[0]
            if "/" in name:
                if first in top_dirs or first == "..":
                    yield number, name
            elif name.endswith(SOURCE_EXTENSIONS) and not fenced and not name.startswith("."):
                yield number, name


def check_references(root, problems):
    top_dirs = {d for d in os.listdir(root) if os.path.isdir(os.path.join(root, d)) and d not in SKIP_DIRS}
    top_dirs -= {"build"}
    basenames = {os.path.basename(f) for f in repo_files(root)}
    for doc in docs(root):
        folder = os.path.dirname(doc)
        with open(os.path.join(root, doc), encoding="utf-8") as f:
            text = f.read()
        for number, name in candidates(text, top_dirs | {"docs"}):
            if name.startswith("link:"):  # a Markdown link resolves from the doc's folder, as a renderer does
                target = os.path.normpath(os.path.join(root, folder, name[5:]))
                if not os.path.exists(target):
                    problems.append(f"{doc}:{number}: links to {name[5:]}, which does not exist")
                continue
            if name.startswith(("build/", "build-asan/")):
                continue
            if "/" not in name:
                if name not in basenames:
                    problems.append(f"{doc}:{number}: names {name}, which is no file of the repository")
                continue
            here = os.path.normpath(os.path.join(root, folder, name))
            at_root = os.path.normpath(os.path.join(root, name))
            inside = lambda p: os.path.commonpath([os.path.abspath(root), os.path.abspath(p)]) == os.path.abspath(root)
            if not ((inside(here) and os.path.exists(here)) or (inside(at_root) and os.path.exists(at_root))):
                problems.append(f"{doc}:{number}: names {name}, which does not exist")


def check_readme(root, problems):
    with open(os.path.join(root, "README.md"), encoding="utf-8") as f:
        readme = f.read()
    lines = readme.count("\n")
    if lines >= 150:
        problems.append(f"README.md: {lines} lines; expected under 150")
    blocks = re.findall(r"```cpp\n(.*?)```", readme, re.S)
    with open(os.path.join(root, "samples", "00_quick_start.cpp"), encoding="utf-8") as f:
        example = f.read()
    if blocks != [example]:
        problems.append("README.md: its one C++ example is not samples/00_quick_start.cpp verbatim")


def check_no_external_contracts(root, problems):
    for name in repo_files(root):
        if name.startswith(ALLOWED_SHARED) and (name.startswith(("tests/", "tools/bench/")) or name in ALLOWED_SHARED):
            continue
        try:
            with open(os.path.join(root, name), encoding="utf-8") as f:
                text = f.read()
        except (UnicodeDecodeError, OSError):
            continue
        for number, line in enumerate(text.split("\n"), 1):
            for word in (EXTERNAL_DESIGN, "../shared"):
                if word in line:
                    problems.append(f"{name}:{number}: mentions {word}, which a clone does not have")


def check_cli_reference(root, cli, problems):
    with open(os.path.join(root, "docs", "cli.md"), encoding="utf-8") as f:
        reference = f.read()
    for command in ("plan", "fit-cylinder", "convert", "render"):
        out = subprocess.run([cli, command, "--help"], capture_output=True, text=True, check=True).stdout
        for option in sorted(set(re.findall(r"^\s+(?:-\w,)?(--[\w-]+)", out, re.M))):
            if option != "--help" and f"`{option}`" not in reference and f"`-{option[2:3]},{option}`" not in reference \
                    and not re.search(r"`-\w," + re.escape(option) + "`", reference):
                problems.append(f"docs/cli.md: no entry for `spacecurve {command} {option}`")


def main():
    if len(sys.argv) not in (2, 3):
        print(__doc__.strip().split("\n")[2].strip(), file=sys.stderr)
        return 2
    root = sys.argv[1]
    problems = []
    check_references(root, problems)
    check_readme(root, problems)
    check_no_external_contracts(root, problems)
    if len(sys.argv) == 3:
        check_cli_reference(root, sys.argv[2], problems)
    for p in problems:
        print(p)
    print(f"check_docs: {len(problems)} problem(s) in {len(docs(root))} docs")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
