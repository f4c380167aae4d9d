"""The type stubs (__init__.pyi) cover the package: every exported name is declared, and
every function's parameters in the stub are the function's own (names, order, keyword-only)."""

import ast
import inspect
import pydoc

import yieldtrack as yt

from conftest import SOURCE_DIR

STUB = ast.parse((SOURCE_DIR / "python" / "yieldtrack" / "__init__.pyi").read_text())


def declared():
    names = {}
    for node in STUB.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names[node.name] = node
        elif isinstance(node, ast.AnnAssign):
            names[node.target.id] = node
        elif isinstance(node, ast.Assign):
            for target in node.targets:
                names[target.id] = node
    return names


def test_every_exported_name_is_in_the_stubs():
    missing = [name for name in yt.__all__ if name not in declared()]
    assert not missing


def stub_parameters(node):
    a = node.args
    return ([(p.arg, "positional") for p in a.posonlyargs + a.args]
            + [(p.arg, "keyword") for p in a.kwonlyargs])


def real_parameters(function):
    kinds = {inspect.Parameter.KEYWORD_ONLY: "keyword"}
    return [(p.name, kinds.get(p.kind, "positional"))
            for p in inspect.signature(function).parameters.values()
            if p.kind != inspect.Parameter.VAR_KEYWORD]


def test_function_signatures_match_the_stubs():
    stubs = declared()
    functions = [n for n in yt.__all__ if inspect.isfunction(getattr(yt, n))]
    assert "sweep" in functions and "simulate" in functions
    for name in functions:
        real = real_parameters(getattr(yt, name))
        stub = stub_parameters(stubs[name])
        # certify's **options are spelled out in the stub as keyword-only parameters
        assert stub[:len(real)] == real, name
        assert all(kind == "keyword" for _, kind in stub[len(real):]), name


def test_help_explains_the_new_functions():
    text = pydoc.render_doc(yt.sweep, renderer=pydoc.plaintext)
    for word in ("on_case", "GIL", "resume", "summary.json", "KeyboardInterrupt"):
        assert word in text, word
    assert "callable" in pydoc.render_doc(yt.plan, renderer=pydoc.plaintext)
    assert "derivative" in (yt.Reference.from_dict.__doc__ or "")
    assert "sweep JSON" in (yt.Sweep.__doc__ or "")
