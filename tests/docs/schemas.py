#!/usr/bin/env python3
"""The JSON Schemas of docs/schema/ against the examples and the readers.

  schemas.py --root DIR --cli PROGRAM

1. Every schema is a valid draft 2020-12 schema.
2. Every JSON file under examples/ validates against the schema of its
   format (EXAMPLES below; a file that matches no rule is an error), and so
   do a reference written by plan-reference and a result written by fit.
3. The bad files of tests/docs/schema_cases/<format>/ (each a reader error
   case) are rejected by the schema and by the reader (exit code 2, nothing
   written).
4. Mutations of every example (an unknown key in each object, each key
   removed, each value replaced by one of another type): every mutation the
   schema rejects is rejected by the reader too (exit code 2).
5. A "$schema" key at the top of a file is accepted by the readers.
"""
import argparse
import copy
import fnmatch
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

import jsonschema

try:  # jsonschema >= 4.18
    from referencing import Registry, Resource
except ImportError:  # Debian 12's python3-jsonschema 4.10
    Registry = None

# (pattern relative to the repository, format); the first match wins.
EXAMPLES = [
    ("examples/paper/model*.json", "model"),
    ("examples/*/model*.json", "model"),
    ("examples/paper/*.json", "scenario"),
    ("examples/loop/*.json", "scenario"),
    ("examples/planner/*.json", "plan"),
    ("examples/design_loop/plan*.json", "plan"),
    ("examples/design_loop/certify*.json", "scenario"),
    ("examples/design_loop/verify*.json", "scenario"),
    ("examples/design_loop/pipeline*.json", "pipeline"),
    ("examples/pipeline/*.json", "pipeline"),
    ("examples/sweep/*_reference.json", "reference"),
    ("examples/sweep/*.json", "sweep"),
    ("examples/fit/fit*.json", "fit"),
    ("examples/fit/design*.json", "design"),
]
TIMEOUT = 120


class Checker:
    def __init__(self, root, cli, work):
        self.root, self.cli, self.work = os.path.abspath(root), os.path.abspath(cli), work
        # Documents are read beside copies of their folders (relative paths resolve as
        # for the originals), never written into the source tree that other tests read.
        self.mirror = os.path.join(work, "source")
        for folder in ("examples", os.path.join("tests", "docs", "schema_cases")):
            shutil.copytree(os.path.join(self.root, folder), os.path.join(self.mirror, folder))
        # The design loop's examples read what fit and plan-reference write
        # (examples/design_loop/README.md): written into the copy as the loop does.
        loop = os.path.join(self.mirror, "examples", "design_loop")
        for command in (["fit", os.path.join(self.mirror, "examples", "fit", "fit.json"),
                         "--output", os.path.join(loop, "fit_result.json"),
                         "--model-out", os.path.join(loop, "fitted_model.json")],
                        ["plan-reference", os.path.join(loop, "plan_startup.json"),
                         "--output", os.path.join(loop, "startup.json")]):
            subprocess.run([self.cli] + command, check=True, capture_output=True, timeout=TIMEOUT)
        self.schema_dir = os.path.join(root, "docs", "schema")
        self.failures = []
        self.schemas = {}
        for path in sorted(glob.glob(os.path.join(self.schema_dir, "*.schema.json"))):
            with open(path, encoding="utf-8") as f:
                schema = json.load(f)
            name = os.path.basename(path)
            try:
                jsonschema.Draft202012Validator.check_schema(schema)
            except jsonschema.SchemaError as error:
                self.fail(f"{name}: not a valid draft 2020-12 schema: {error.message}")
            if schema.get("$schema") != "https://json-schema.org/draft/2020-12/schema":
                self.fail(f"{name}: \"$schema\" must name draft 2020-12")
            self.schemas[name[: -len(".schema.json")]] = schema
        self.validators = {fmt: validator(fmt, self.schemas) for fmt in self.schemas}

    def fail(self, message):
        self.failures.append(message)

    def schema_errors(self, fmt, document):
        return [f"{'/'.join(map(str, e.absolute_path)) or '(top)'}: {e.message}"
                for e in self.validators[fmt].iter_errors(document)]

    # --- the readers -----------------------------------------------------
    def read(self, fmt, document, base_dir):
        """Runs the reader of `fmt` on `document` (written into the copy of
        base_dir so that relative paths resolve as for the original file). Returns
        (exit code, output, whether an output was written)."""
        relative = os.path.relpath(base_dir, self.root)
        if not relative.startswith(".."):
            base_dir = os.path.join(self.mirror, relative)
        handle, path = tempfile.mkstemp(suffix=".json", dir=base_dir, prefix=".schema-case-")
        with os.fdopen(handle, "w", encoding="utf-8") as f:
            json.dump(document, f)
        scratch = tempfile.mkdtemp(dir=self.work)  # one per call: calls run in parallel
        try:
            return self.run_reader(fmt, path, os.path.join(scratch, "out"))
        finally:
            os.remove(path)
            subprocess.run(["rm", "-rf", scratch], check=True)

    def run_reader(self, fmt, path, out):
        subprocess.run(["rm", "-rf", out], check=True)
        if fmt == "model":
            command = [self.cli, "analyze-model", path, "--output", out]
        elif fmt == "scenario":
            command = [self.cli, "verify-tracking", path, "--output", out]
        elif fmt == "plan":
            command = [self.cli, "plan-reference", path, "--output", out]
        elif fmt == "pipeline":
            command = [self.cli, "pipeline", path, "--out-dir", out, "--quiet"]
        elif fmt == "sweep":
            command = [self.cli, "sweep", path, "--out-dir", out, "--quiet", "--no-figures"]
        elif fmt == "fit":
            command = [self.cli, "fit", path, "--output", out]
        elif fmt == "design":
            command = [self.cli, "design-experiment", path, "--output", out]
        elif fmt == "reference":
            scenario = {
                "model": os.path.join(self.root, "examples", "paper", "model.json"),
                "initial_profile": {"equilibrium": 1.0},
                "reference": {"type": "file", "path": path},
                "simulation": {"horizon": 1.0},
            }
            wrapper = os.path.join(os.path.dirname(out), "reference-scenario.json")
            with open(wrapper, "w", encoding="utf-8") as f:
                json.dump(scenario, f)
            command = [self.cli, "verify-tracking", wrapper, "--output", out]
        else:
            raise ValueError(fmt)
        try:
            done = subprocess.run(command, capture_output=True, text=True, timeout=TIMEOUT,
                                  cwd=self.work)
        except subprocess.TimeoutExpired:
            return None, "timed out", os.path.exists(out)
        return done.returncode, done.stdout + done.stderr, os.path.exists(out)

    # --- the checks ------------------------------------------------------
    def examples(self):
        found = []
        for path in sorted(glob.glob(os.path.join(self.root, "examples", "**", "*.json"),
                                     recursive=True)):
            relative = os.path.relpath(path, self.root)
            fmt = next((f for pattern, f in EXAMPLES if fnmatch.fnmatch(relative, pattern)), None)
            if fmt is None:
                self.fail(f"{relative}: no schema rule for this example (tests/docs/schemas.py)")
                continue
            if fmt not in self.validators:
                self.fail(f"{relative}: format {fmt} has no docs/schema/{fmt}.schema.json")
                continue
            with open(path, encoding="utf-8") as f:
                document = json.load(f)
            errors = self.schema_errors(fmt, document)
            if errors:
                self.fail(f"{relative}: does not validate against {fmt}.schema.json:\n  "
                          + "\n  ".join(errors))
            found.append((relative, fmt, document, os.path.dirname(path)))
        return found

    def written(self, reader, spec, fmt, what):
        """Runs `reader` on `spec` and checks that what it wrote validates against `fmt`."""
        out = os.path.join(self.work, f"written-{fmt}.json")
        code, output, _ = self.run_reader(reader, spec, out)
        if code != 0:
            self.fail(f"{what} on {spec} failed ({code}):\n{output}")
            return None
        with open(out, encoding="utf-8") as f:
            document = json.load(f)
        errors = self.schema_errors(fmt, document)
        if errors:
            self.fail(f"what {what} wrote does not validate against {fmt}.schema.json:\n  "
                      + "\n  ".join(errors))
        return document

    def planned_reference(self):
        plan = os.path.join(self.root, "examples", "planner", "startup_min_time.json")
        document = self.written("plan", plan, "reference", "plan-reference")
        return [] if document is None else [("plan-reference output", "reference", document,
                                             self.work)]

    def fit_result(self):
        """A result written by fit validates against fit_result.schema.json."""
        self.written("fit", os.path.join(self.mirror, "examples", "fit", "fit.json"), "fit_result",
                     "fit")

    def bad_cases(self):
        count = 0
        cases = os.path.join(self.root, "tests", "docs", "schema_cases")
        for path in sorted(glob.glob(os.path.join(cases, "*", "*.json"))):
            fmt = os.path.basename(os.path.dirname(path))
            relative = os.path.relpath(path, self.root)
            with open(path, encoding="utf-8") as f:
                document = json.load(f)
            count += 1
            if not self.schema_errors(fmt, document):
                self.fail(f"{relative}: a reader error case that {fmt}.schema.json accepts")
            code, output, written = self.read(fmt, document, os.path.dirname(path))
            if code != 2 or written:
                self.fail(f"{relative}: the reader gave exit code {code} (expected 2)"
                          f"{', and wrote an output' if written else ''}:\n{output}")
        return count

    def mutations(self, examples):
        cases, seen = [], set()
        for name, fmt, document, base_dir in examples:
            for where, mutated in mutate(document):
                if (fmt, where) in seen or not self.schema_errors(fmt, mutated):
                    continue  # the same mutation of another example of the format
                seen.add((fmt, where))
                cases.append((name, fmt, where, mutated, base_dir))
        # the reader runs are independent processes: run them on every core,
        # and report in the order of the cases
        with ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
            runs = list(pool.map(lambda c: self.read(c[1], c[3], c[4]), cases))
        for (name, fmt, where, _, _), (code, output, _) in zip(cases, runs):
            if code != 2:
                self.fail(f"{name}, {where}: {fmt}.schema.json rejects it, the reader gave "
                          f"exit code {code}:\n{output[-2000:]}")
        return len(cases)

    def schema_key(self, examples):
        quick = {"model", "plan"}
        for name, fmt, document, base_dir in examples:
            if fmt in quick and isinstance(document, dict):
                quick.discard(fmt)
                marked = dict(document)
                marked["$schema"] = f"docs/schema/{fmt}.schema.json"
                code, output, _ = self.read(fmt, marked, base_dir)
                if code != 0 or self.schema_errors(fmt, marked):
                    self.fail(f"{name} with a \"$schema\" key: exit code {code}:\n{output}")


def validator(fmt, schemas):
    """A draft 2020-12 validator of `fmt` that resolves the relative
    references between the schema files ("model.schema.json#/$defs/...")."""
    files = {f"{name}.schema.json": schema for name, schema in schemas.items()}
    if Registry is not None:
        registry = Registry().with_resources(
            (name, Resource.from_contents(schema)) for name, schema in files.items())
        return jsonschema.Draft202012Validator(schemas[fmt], registry=registry)
    resolver = jsonschema.RefResolver(f"{fmt}.schema.json", schemas[fmt], store=files)
    return jsonschema.Draft202012Validator(schemas[fmt], resolver=resolver)


def paths(node, prefix=()):
    """Every (path, value) of a JSON document, parents first."""
    yield prefix, node
    if isinstance(node, dict):
        for key, value in node.items():
            yield from paths(value, prefix + (key,))
    elif isinstance(node, list):
        for index, value in enumerate(node):
            yield from paths(value, prefix + (index,))


def replaced(document, path, value=None, remove=False):
    result = copy.deepcopy(document)
    parent = result
    for step in path[:-1]:
        parent = parent[step]
    if remove:
        del parent[path[-1]]
    else:
        parent[path[-1]] = value
    return result


def other_type(value):
    if isinstance(value, bool):
        return "yes"
    if isinstance(value, (int, float)):
        return "7"
    if isinstance(value, str):
        return 7
    if isinstance(value, list):
        return {"zz": 1}
    if isinstance(value, dict):
        return [1]
    return 1


def mutate(document):
    for path, value in paths(document):
        label = "/".join(map(str, path)) or "(top)"
        if isinstance(value, dict):
            if path and path[-1] == "constants":
                continue  # any name is a constant
            extended = copy.deepcopy(value)
            extended["zz_unknown_key"] = 1
            yield f"unknown key in {label}", (replaced(document, path, extended) if path
                                              else extended)
            for key in value:
                if key == "$schema":
                    continue
                yield f"{label}/{key} removed", replaced(document, path + (key,), remove=True)
        if any(step in ("samples", "report") for step in path[:-1]):
            continue  # informative parts, not read
        if path and isinstance(path[-1], int) and path[-1] > 0:
            continue  # the first element of a list stands for the others
        if path:
            yield f"{label} of another type", replaced(document, path, other_type(value))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--root", required=True)
    parser.add_argument("--cli", required=True)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="yieldtrack-schemas-") as work:
        checker = Checker(args.root, args.cli, work)
        examples = checker.examples() + checker.planned_reference()
        checker.fit_result()
        bad = checker.bad_cases()
        mutated = checker.mutations(examples)
        checker.schema_key(examples)
    for failure in checker.failures:
        print(failure, file=sys.stderr)
    print(f"{len(checker.schemas)} schemas, {len(examples)} examples, {bad} bad cases, "
          f"{mutated} mutations rejected by schema and reader; {len(checker.failures)} failures")
    return 1 if checker.failures else 0


if __name__ == "__main__":
    sys.exit(main())
