"""Every `>>>` example of the module's docstrings and of its type stub runs as written
(doctest, small budgets), and the option keys the docs and messages suggest exist."""

import ast
import doctest
import inspect
import os
import re
import tempfile

import pytest

import gaitopt

STUB = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "gaitopt.pyi")
FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE | doctest.IGNORE_EXCEPTION_DETAIL


def module_docstrings():
    """(name, docstring) of the module, its functions, classes, methods and properties."""
    found = [("gaitopt", gaitopt.__doc__)]
    for name, value in vars(gaitopt).items():
        if name.startswith("_"):
            continue
        if inspect.isclass(value):
            found.append((name, value.__doc__))
            for member, attribute in vars(value).items():
                if member.startswith("__") and member != "__init__":
                    continue
                found.append((f"{name}.{member}", getattr(attribute, "__doc__", None)))
        elif callable(value):
            found.append((name, value.__doc__))
    return [(name, doc) for name, doc in found if doc]


def stub_docstrings():
    """(name, docstring) of every definition of gaitopt.pyi."""
    tree = ast.parse(open(STUB).read())
    found = [("gaitopt.pyi", ast.get_docstring(tree))]
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            found.append((f"gaitopt.pyi:{node.name}", ast.get_docstring(node)))
    return [(name, doc) for name, doc in found if doc]


EXAMPLES = [(name, doc) for name, doc in module_docstrings() + stub_docstrings() if ">>>" in doc]


def test_the_public_calls_have_examples():
    names = {name for name, _ in EXAMPLES}
    for name in ("optimize", "compare", "sweep", "record_run", "summarize", "Budget",
                 "GaitProblem", "TestProblem", "Problem.evaluate", "Problem.evaluate_batch"):
        assert name in names, name


@pytest.mark.parametrize("name,doc", EXAMPLES, ids=[name for name, _ in EXAMPLES])
def test_docstring_example_runs_as_written(name, doc, tmp_path, monkeypatch):
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))  # the examples' folders
    test = doctest.DocTestParser().get_doctest(doc, {"gaitopt": gaitopt}, name, None, 0)
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    output = []
    runner.run(test, out=output.append)
    result = runner.summarize(verbose=False)
    assert result.attempted > 0
    assert result.failed == 0, "".join(output)


def suggested_keys(text):
    """The 'NAME.KEY' option keys a text suggests (in quotes, NAME an optimizer)."""
    return re.findall(r"'((?:ssga|cmaes|crs2|isres|random)\.[a-z_0-9]+)'", text)


def test_every_option_key_the_docs_suggest_is_accepted(tmp_path):
    sphere = gaitopt.TestProblem("sphere", dim=2)
    docs = "".join(doc for _, doc in module_docstrings() + stub_docstrings())
    keys = set(suggested_keys(docs))
    assert keys, "no NAME.KEY example in the docs"
    for i, key in enumerate(sorted(keys)):
        optimizer = key.split(".")[0]
        try:
            gaitopt.compare([optimizer], sphere, 12, 1, str(tmp_path / str(i)), **{key: 6})
        except ValueError as e:  # a value out of the option's range is fine here
            assert "unknown option" not in str(e), str(e)


def test_the_key_the_undotted_option_error_suggests_is_accepted(tmp_path):
    sphere = gaitopt.TestProblem("sphere", dim=2)
    with pytest.raises(ValueError, match="names no optimizer") as refused:
        gaitopt.compare(["ssga"], sphere, 12, 1, str(tmp_path / "c"), population=6)
    keys = suggested_keys(str(refused.value))
    assert keys, str(refused.value)
    result = gaitopt.compare(["ssga"], sphere, 12, 1, str(tmp_path / "c"), **{keys[0]: 6})
    assert result["runs_executed"] == 1
