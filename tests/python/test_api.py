"""The package's surface: the stubs match the module, docstrings are there, the notebook is
committed without outputs."""
import ast
import json
import os
import pathlib

import papilio

HERE = pathlib.Path(__file__).resolve().parent
SOURCE = HERE.parent.parent


def stub_names():
    tree = ast.parse((pathlib.Path(papilio.__file__).with_suffix(".pyi")).read_text())
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
    return names - {"_Path"}


def test_stubs_declare_exactly_the_public_api():
    assert stub_names() == set(papilio.__all__) | {"__version__"}
    for name in papilio.__all__:
        assert hasattr(papilio, name), name


def test_stubs_declare_every_capture_member():
    tree = ast.parse((pathlib.Path(papilio.__file__).with_suffix(".pyi")).read_text())
    capture = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == "Capture")
    declared = {n.name for n in capture.body if isinstance(n, ast.FunctionDef)}
    public = {n for n in dir(papilio.Capture) if not n.startswith("__")} | {"__len__"}
    assert declared == public


def test_every_function_documents_itself():
    for name in papilio.__all__:
        doc = getattr(papilio, name).__doc__
        assert doc and len(doc) > 40, name
    assert "rate_hz (float)" in papilio.read.__doc__  # the keyword table's lines
    assert "missing_fraction (float)" in papilio.synth.__doc__


def test_error_classes():
    assert issubclass(papilio.DataError, papilio.Error) and issubclass(papilio.DataError, ValueError)
    assert issubclass(papilio.UsageError, ValueError)
    assert issubclass(papilio.FileError, OSError)


def test_version_is_the_clis(cli):
    assert cli.run("--version").stdout.strip() == f"papilio {papilio.__version__}"


def test_the_notebook_is_committed_without_outputs():
    notebook = json.loads((SOURCE / "docs/examples/quickstart.ipynb").read_text())
    for cell in notebook["cells"]:
        if cell["cell_type"] == "code":
            assert cell.get("outputs", []) == [] and cell.get("execution_count") is None
