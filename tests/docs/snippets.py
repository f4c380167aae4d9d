#!/usr/bin/env python3
"""The manual's snippets, checked: every fenced block of README.md,
CONTRIBUTING.md, docs/*.md and examples/*/README.md is tagged, every ```sh block runs, every ```cpp
block compiles (and runs when it has a main), and every ```text block that
follows a run is found in that run's output.

  snippets.py fences PAGE...                     every fence has a known tag
  snippets.py extract-cpp --root DIR --output F PAGE...
                                                 one C++ file with every cpp block
  snippets.py run PAGE --root DIR --cli PROGRAM --snippets PROGRAM
                                                 run the page's sh and cpp blocks
  snippets.py names PAGE --root DIR              the functions a page's tables name exist
  snippets.py commands --root DIR --cli PROGRAM  the README lists every command
  snippets.py ci --root DIR                      CI runs the README's test command
  snippets.py links PAGE...                      relative links and their anchors resolve
  snippets.py internal --root DIR                no machine paths or internal references

Conventions (CONTRIBUTING.md, "Documentation"):
  ```sh       run by bash -e in a fresh temporary directory holding a copy of
              examples/, with the yieldtrack program first on PATH; the blocks
              of one page run in order in the same directory. The block must
              exit 0, or N if its first line is "# exit code N".
  ```text     shown output; right after a ```sh or runnable ```cpp block (only
              blank lines between) each of its lines must be a line of that
              block's output (timings such as "14.45 ms" may differ; a line
              "..." is skipped, a line ending in "..." matches its start).
  ```cpp      compiled against the library; a block with main() is also run,
              like an sh block. A block without main() is the body of a
              function (with using namespace yieldtrack), unless its first
              line is "// file scope".
  ```console  set-up commands that cannot run inside a test (not run).
  ```json ```python ```cmake   shown (```python blocks are run by the Python tests).
"""
import argparse
import glob
import os
import re
import shutil
import subprocess
import sys
import tempfile

TAGS = {"sh", "text", "console", "cpp", "json", "python", "cmake"}
FENCE = re.compile(r"^(\s*)```(.*)$")
TIMING = re.compile(r"\d+(?:\.\d+)?(?:e[-+]?\d+)?\s*(?:ms|us|s)\b")


class Block:
    def __init__(self, page, line, tag, text):
        self.page, self.line, self.tag, self.text = page, line, tag, text
        self.follows_run = None  # the runnable block a text block shows the output of

    def where(self):
        return f"{self.page}:{self.line}"


def parse(page):
    """The fenced blocks of a page, with the line of their opening fence."""
    blocks, errors, current, previous = [], [], None, None
    with open(page, encoding="utf-8") as f:
        lines = f.read().split("\n")
    for number, line in enumerate(lines, 1):
        match = FENCE.match(line)
        if current is None:
            if match:
                tag = match.group(2).strip()
                if tag not in TAGS:
                    errors.append(f"{page}:{number}: fence tagged '{tag}': use one of "
                                  + ", ".join(sorted(TAGS)))
                current = Block(page, number, tag, [])
            elif line.strip() and previous is not None:
                previous = None  # prose between a run and a text block
            if re.match(r"^(    |\t)\s*(\$ |yieldtrack )", line):
                errors.append(f"{page}:{number}: a command in an indented block: "
                              "put it in a ```sh block (run by the tests) or ```console")
        elif match and not match.group(2).strip():
            current.text = "\n".join(current.text) + "\n"
            if current.tag == "text" and previous is not None:
                current.follows_run = previous
            blocks.append(current)
            previous = current if runnable(current) else None
            current = None
        else:
            current.text.append(line)
    if current is not None:
        errors.append(f"{page}:{current.line}: fence never closed")
    return blocks, errors


def has_main(block):
    return re.search(r"\bint\s+main\s*\(", block.text) is not None


def runnable(block):
    return block.tag == "sh" or (block.tag == "cpp" and has_main(block))


def snippet_id(root, block, index):
    stem = os.path.relpath(block.page, root).replace(os.sep, "_").replace(".md", "")
    return re.sub(r"\W", "_", stem).lower() + f"_{index}"


def cpp_blocks(root, pages, parsed=None):
    for page in pages:
        blocks = parsed if parsed is not None else parse(page)[0]
        for index, block in enumerate(b for b in blocks if b.tag == "cpp"):
            yield snippet_id(root, block, index), block


def generated_cpp(root, pages, umbrella):
    """One translation unit: every cpp block in its own namespace, and a main
    that runs the block named by argv[1]."""
    includes = ["<cmath>", "<iostream>", "<string>", "<vector>", "<yieldtrack/yieldtrack.h>"]
    bodies, runs = [], []
    snippets = list(cpp_blocks(root, pages))
    if umbrella:
        snippets.append(("umbrella_header_example", umbrella_example(umbrella)))
    for name, block in snippets:
        code, first_line = [], block.line + 1
        for offset, line in enumerate(block.text.rstrip("\n").split("\n")):
            if line.startswith("#include"):
                includes.append(line.split(None, 1)[1].strip())
                code.append("")
            else:
                code.append(line)
        text = "\n".join(code)
        location = f'#line {first_line} "{os.path.relpath(block.page, root)}"'
        if has_main(block):
            takes_arguments = re.search(r"\bmain\s*\(\s*\)", text) is None
            text = re.sub(r"\bint\s+main\s*\(", "int snippet_main(", text)
            bodies.append(f"namespace {name} {{\n{location}\n{text}\n}}  // namespace {name}\n")
            call = "(argc - 1, argv + 1)" if takes_arguments else "()"
            runs.append(f'  if (name == "{name}") return {name}::snippet_main{call};')
        elif text.lstrip().startswith("// file scope"):
            bodies.append(f"namespace {name} {{\nusing namespace yieldtrack;\n{location}\n"
                          f"{text}\n}}  // namespace {name}\n")
        else:
            bodies.append(f"namespace {name} {{\n[[maybe_unused]] void fragment() {{\n"
                          f"  using namespace yieldtrack;\n{location}\n{text}\n}}\n"
                          f"}}  // namespace {name}\n")
    unique = list(dict.fromkeys(includes))
    return ("// Generated from the manual's ```cpp blocks by tests/docs/snippets.py.\n"
            "#pragma GCC diagnostic ignored \"-Wunused-variable\"\n"
            "#pragma GCC diagnostic ignored \"-Wunused-but-set-variable\"\n"
            + "".join(f"#include {i}\n" for i in unique) + "\n" + "\n".join(bodies)
            + "\nint main(int argc, char** argv) {\n"
            "  if (argc < 2) return 2;\n  const std::string name = argv[1];\n"
            + "\n".join(runs) + '\n  std::cerr << "no snippet " << name << "\\n";\n'
            "  return 2;\n}\n")


def umbrella_example(header):
    """The usage example in the umbrella header's comment: the lines of the
    comment after "The usual flow", indented by two or more spaces."""
    with open(header, encoding="utf-8") as f:
        lines = f.read().split("\n")
    start = next(i for i, l in enumerate(lines) if "The usual flow" in l)
    code = []
    for line in lines[start + 1:]:
        if not line.startswith("//   "):
            break
        code.append(line[5:])
    if not code:
        sys.exit(f"{header}: no example after 'The usual flow'")
    return Block(header, start + 1, "cpp", "\n".join(code) + "\n")


def normalise(line):
    return TIMING.sub("<time>", line.strip())


def check_output(block, output):
    """The lines of a text block that the run did not print. A quoted line
    must be a whole output line (surrounding blanks aside); one that ends in
    "..." stands for every line that starts with the rest."""
    found = [normalise(l) for l in output.split("\n")]
    missing = []
    for line in block.text.split("\n"):
        wanted = normalise(line)
        if not wanted or wanted == "...":
            continue
        if wanted.endswith("...") and any(f.startswith(wanted[:-3]) for f in found):
            continue
        if wanted not in found:
            missing.append(line)
    return missing


def expected_status(block):
    match = re.match(r"\s*#\s*exit code (\d+)", block.text)
    return int(match.group(1)) if match else 0


def run_page(page, root, cli, snippets):
    blocks, errors = parse(page)
    if errors:
        return errors
    failures, outputs = [], {}
    cpp_ids = {id(b): name for name, b in cpp_blocks(root, [page], blocks)}
    with tempfile.TemporaryDirectory(prefix="yieldtrack-docs-") as work:
        shutil.copytree(os.path.join(root, "examples"), os.path.join(work, "examples"))
        env = dict(os.environ)
        env["PATH"] = os.path.dirname(os.path.abspath(cli)) + os.pathsep + env.get("PATH", "")
        for block in blocks:
            if runnable(block):
                if block.tag == "sh":
                    command = ["bash", "-e", "-o", "pipefail", "-c", block.text]
                else:
                    command = [snippets, cpp_ids[id(block)]]
                try:
                    done = subprocess.run(command, cwd=work, env=env, capture_output=True,
                                          text=True, timeout=600)
                except subprocess.TimeoutExpired:
                    failures.append(f"{block.where()}: timed out")
                    continue
                outputs[id(block)] = done.stdout + done.stderr
                wanted = expected_status(block)
                if done.returncode != wanted:
                    failures.append(f"{block.where()}: exit code {done.returncode}, expected "
                                    f"{wanted}\n--- output ---\n{outputs[id(block)]}")
            elif block.tag == "text" and block.follows_run is not None:
                output = outputs.get(id(block.follows_run))
                if output is None:
                    continue  # its run failed, already reported
                missing = check_output(block, output)
                if missing:
                    failures.append(f"{block.where()}: quoted output not printed by the run at "
                                    f"{block.follows_run.where()}:\n  "
                                    + "\n  ".join(missing) + f"\n--- output ---\n{output}")
    return failures


def check_names(root, page):
    """Every identifier in the last column of the page's tables (the code that
    implements an equation) is declared in a public header."""
    headers = ""
    for path in glob.glob(os.path.join(root, "include", "yieldtrack", "**", "*.h"), recursive=True):
        with open(path, encoding="utf-8") as f:
            headers += f.read()
    missing = []
    with open(page, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if not line.startswith("|") or len(cells) < 3 or set(cells[-1]) <= set("-: "):
                continue
            for name in re.findall(r"`([A-Za-z_][A-Za-z0-9_]*(?:::[A-Za-z_][A-Za-z0-9_]*)*)`",
                                   cells[-1]):
                last = name.split("::")[-1]
                if not re.search(r"\b" + re.escape(last) + r"\b", headers):
                    missing.append(f"{page}:{number}: {name} is not declared in a public header")
    print("\n".join(missing) if missing else f"{page}: every name is declared")
    return 1 if missing else 0


def check_commands(root, cli):
    """The README's command table lists exactly the commands the program has."""
    done = subprocess.run([cli, "--help"], capture_output=True, text=True, timeout=60)
    listed = done.stdout.split("Subcommands:", 1)[-1]
    program = set(re.findall(r"(?m)^  ([a-z][a-z-]*)\s{2,}", listed))
    with open(os.path.join(root, "README.md"), encoding="utf-8") as f:
        readme = set(re.findall(r"(?m)^\| `yieldtrack ([a-z][a-z-]*)", f.read()))
    if not program or program != readme:
        print(f"yieldtrack --help lists {sorted(program)}, the README's command table "
              f"{sorted(readme)}")
        return 1
    print(f"the README lists every command: {', '.join(sorted(program))}")
    return 0


def anchors(page):
    """The anchors GitHub makes for a page's headings."""
    with open(page, encoding="utf-8") as f:
        text = re.sub(r"(?ms)^```.*?^```", "", f.read())
    slugs = set()
    for heading in re.findall(r"(?m)^#+ (.*)$", text):
        slug = re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")
        slugs.add(slug)
    return slugs


def check_links(pages):
    """Every relative link of the pages names a file that exists (and a
    heading of it, for a link with #anchor)."""
    broken = []
    for page in pages:
        with open(page, encoding="utf-8") as f:
            text = re.sub(r"(?ms)^```.*?^```", "", f.read())
        for target in re.findall(r"\]\(([^)\s]+)\)", text):
            if re.match(r"[a-z]+:", target):
                continue  # an absolute URL
            path, _, anchor = target.partition("#")
            file = os.path.normpath(os.path.join(os.path.dirname(page), path)) if path else page
            if not os.path.exists(file):
                broken.append(f"{page}: link to {target}: no such file")
            elif anchor and file.endswith(".md") and anchor not in anchors(file):
                broken.append(f"{page}: link to {target}: no such heading")
    print("\n".join(broken) if broken else f"{len(pages)} pages: every link resolves")
    return 1 if broken else 0


# Spelled in pieces so that this file does not match itself.
INTERNAL = re.compile("|".join([r"/" + "work/", r"\b" + "DES" + r"IGN\b", r"\b" + "TE" + r"AM\.md\b",
                                r"\b" + "iss" + r"ues? #?\d+\b"]))
SOURCES = (".h", ".cpp", ".md", ".json", ".py", ".cmake", ".txt", ".in")


def check_internal(root):
    """The repository speaks to users and contributors: no machine paths and
    no references to internal notes or trackers, in code, docs or scripts."""
    found = []
    for folder, dirs, files in os.walk(root):
        dirs[:] = [d for d in dirs if not d.startswith((".", "build", "out"))]
        for name in files:
            path = os.path.join(folder, name)
            if not (name.endswith(SOURCES) or os.path.relpath(folder, root) in ("scripts", ".ci")):
                continue
            with open(path, encoding="utf-8", errors="replace") as f:
                for number, line in enumerate(f, 1):
                    if INTERNAL.search(line):
                        found.append(f"{os.path.relpath(path, root)}:{number}: {line.strip()}")
    print("\n".join(found) if found else "no machine paths or internal references")
    return 1 if found else 0


def check_ci(root):
    """CI runs exactly the test command of the README's set-up block."""
    blocks, _ = parse(os.path.join(root, "README.md"))
    setup = next((b for b in blocks if b.tag == "console"), None)
    commands = [l.split("#")[0].strip() for l in setup.text.split("\n")] if setup else []
    tests = [c for c in commands if c.startswith("scripts/test")]
    with open(os.path.join(root, ".ci", "run"), encoding="utf-8") as f:
        ci = [l.strip() for l in f if l.strip() and not l.startswith("#")]
    runs = [l.removeprefix("exec ").strip() for l in ci]
    if len(tests) != 1 or tests[0] not in runs:
        print(f"README's test command {tests} is not what .ci/run runs: {ci}")
        return 1
    print(f"CI runs the README's test command: {tests[0]}")
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    fences = sub.add_parser("fences")
    fences.add_argument("pages", nargs="+")
    extract = sub.add_parser("extract-cpp")
    extract.add_argument("--root", required=True)
    extract.add_argument("--output", required=True)
    extract.add_argument("--umbrella")
    extract.add_argument("pages", nargs="+")
    names = sub.add_parser("names")
    names.add_argument("page")
    names.add_argument("--root", required=True)
    commands = sub.add_parser("commands")
    commands.add_argument("--root", required=True)
    commands.add_argument("--cli", required=True)
    links = sub.add_parser("links")
    links.add_argument("pages", nargs="+")
    internal = sub.add_parser("internal")
    internal.add_argument("--root", required=True)
    ci = sub.add_parser("ci")
    ci.add_argument("--root", required=True)
    run = sub.add_parser("run")
    run.add_argument("page")
    run.add_argument("--root", required=True)
    run.add_argument("--cli", required=True)
    run.add_argument("--snippets", required=True)
    args = parser.parse_args()

    if args.command == "fences":
        errors = [e for page in args.pages for e in parse(page)[1]]
        print("\n".join(errors) if errors else f"{len(args.pages)} pages: every fence is tagged")
        return 1 if errors else 0
    if args.command == "names":
        return check_names(args.root, args.page)
    if args.command == "commands":
        return check_commands(args.root, args.cli)
    if args.command == "links":
        return check_links(args.pages)
    if args.command == "internal":
        return check_internal(args.root)
    if args.command == "ci":
        return check_ci(args.root)
    if args.command == "extract-cpp":
        text = generated_cpp(args.root, args.pages, args.umbrella)
        old = open(args.output).read() if os.path.exists(args.output) else None
        if text != old:
            with open(args.output, "w", encoding="utf-8") as f:
                f.write(text)
        return 0
    failures = run_page(args.page, args.root, args.cli, args.snippets)
    for failure in failures:
        print(failure, file=sys.stderr)
    if not failures:
        print(f"{args.page}: every snippet ran and every quoted output matched")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
