"""The package's documentation, run: every Python block of the READMEs and
docs/python.md executes and passes `mypy --strict` against the shipped
stubs, the stubs themselves pass it, and every public function, class and
method of jm, jm.sim and jm.hirdls has a docstring example that doctest
runs and that holds."""

import doctest
import importlib.util
import inspect
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import jm

ROOT = pathlib.Path(__file__).resolve().parents[2]
#: Every page with Python examples a user reads: the project's README, the
#: package's own and the Python guide.
PAGES = [ROOT / "README.md", ROOT / "python" / "README.md", ROOT / "docs" / "python.md"]


def python_blocks(path):
    """The ```python blocks of a Markdown file, in order."""
    return [b.split("```", 1)[0] for b in path.read_text().split("```python\n")[1:]]


def all_blocks():
    """(page name, index, source) of every Python block of PAGES."""
    return [
        (str(page.relative_to(ROOT)), i, block)
        for page in PAGES
        for i, block in enumerate(python_blocks(page))
    ]


def test_the_pages_have_their_examples():
    """The pages have the blocks the tests below run (so that a block
    dropped by a bad edit, a fence misspelt, is noticed): the README's
    quick start and control loop, the package README's quick start, control
    loop and shapers, the guide's six."""
    counts = {p: sum(1 for q, _, _ in all_blocks() if q == p) for p in {q for q, _, _ in all_blocks()}}
    assert counts == {"README.md": 2, "python/README.md": 3, "docs/python.md": 6}


@pytest.mark.parametrize("page,index,block", all_blocks(), ids=lambda x: str(x)[:20])
def test_every_page_example_runs(page, index, block, capsys, tmp_path, monkeypatch):
    """Each block, as it is, in a fresh namespace (in a scratch directory:
    a block may write files). What each prints is checked by the tests of
    its subject (test_jm, test_plan, test_shapers)."""
    monkeypatch.chdir(tmp_path)
    exec(compile(block, f"{page} block {index}", "exec"), {"__name__": "__main__"})
    capsys.readouterr()


def mypy_or_skip():
    """Skips when mypy is not installed, unless JM_REQUIRE_MYPY=1 (CI), which
    makes its absence a failure."""
    if importlib.util.find_spec("mypy") is None:
        message = "mypy is not installed: `pip install mypy` to check the stubs and the examples"
        if os.environ.get("JM_REQUIRE_MYPY") == "1":
            pytest.fail(f"JM_REQUIRE_MYPY=1 but {message}")
        pytest.skip(message)


def run_mypy(*args, cwd):
    """mypy --strict on args in cwd, run by this interpreter, so that it
    finds the jm this suite imports (installed, or a development install's
    path) and its stubs (py.typed)."""
    env = {k: v for k, v in os.environ.items() if k != "MYPYPATH"}
    cmd = [sys.executable, "-m", "mypy", "--strict", "--no-error-summary", "--cache-dir", str(cwd / ".mypy_cache"), *args]
    return subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)


def test_the_examples_pass_mypy_strict(tmp_path):
    """Every block of PAGES, each a module of its own, passes `mypy --strict`
    with the package's stubs: the calls they make are typed as they are
    used."""
    mypy_or_skip()
    files = []
    for page, i, block in all_blocks():
        name = "ex_" + page.replace("/", "_").replace(".", "_") + f"_{i}.py"
        (tmp_path / name).write_text(block)
        files.append(name)
    out = run_mypy(*files, cwd=tmp_path)
    assert out.returncode == 0, out.stdout + out.stderr


def test_the_stubs_pass_mypy_strict(tmp_path):
    """The stubs themselves (jm, jm.sim, jm.hirdls), as the package ships
    them, pass `mypy --strict` (checked as files of their own: mypy does
    not report an installed package's errors)."""
    mypy_or_skip()
    shipped = pathlib.Path(jm.__file__).resolve().parent
    stubs = sorted(p.name for p in shipped.glob("*.pyi"))
    assert stubs == ["__init__.pyi", "hirdls.pyi", "sim.pyi"] and (shipped / "py.typed").exists()
    (tmp_path / "jm").mkdir()
    for name in stubs:
        (tmp_path / "jm" / name).write_text((shipped / name).read_text())
    out = run_mypy(*(f"jm/{name}" for name in stubs), cwd=tmp_path)
    assert out.returncode == 0, out.stdout + out.stderr


def test_the_stubs_reject_what_raises(tmp_path):
    """The stubs type what the objects do: a Move's fields are read-only
    (assignment raises), a header's fields are floats, eval takes a list.
    mypy --strict flags the first and accepts the others."""
    mypy_or_skip()
    (tmp_path / "uses.py").write_text(
        "import jm\n"
        "m = jm.Move(0.0, 1.0, v_max=0.67, a_max=0.2, posicast=[0.8, 0.0])\n"
        "t = jm.fastest('TylerA', 0.1, [m], rule=jm.SearchRule.SHORTEST)\n"
        "x: float = t.headers[0].a1 + t.duration\n"
        "p, v, a = t.eval([0.5, 1.0])\n"
        "m.pf = 2.0\n"
    )
    out = run_mypy("uses.py", cwd=tmp_path)
    lines = [line for line in out.stdout.splitlines() if "error:" in line]
    assert len(lines) == 1 and lines[0].startswith("uses.py:6:") and '"pf"' in lines[0], out.stdout


def public_api():
    """(qualified name, object) of every public function, class and method
    of jm, jm.sim and jm.hirdls: the names in their __all__ that are
    routines or classes, and each class's own methods (dunder methods and
    properties aside)."""
    found = []
    for module in (jm, jm.sim, jm.hirdls):
        for name in module.__all__:
            obj = getattr(module, name)
            if not (inspect.isroutine(obj) or inspect.isclass(obj)):
                continue
            if inspect.ismodule(obj):
                continue
            qual = f"{module.__name__}.{name}"
            found.append((qual, obj))
            if inspect.isclass(obj) and not issubclass(obj, BaseException):
                for attr, member in vars(obj).items():
                    if attr.startswith("_") or not inspect.isroutine(member):
                        continue
                    found.append((f"{qual}.{attr}", member))
    return found


#: Methods whose docstrings another change owns; each is shown by an
#: example in its class's docstring instead (Online's: a control loop).
EXAMPLE_ELSEWHERE: dict = {}


def test_every_public_function_has_an_example():
    api = dict(public_api())
    assert {"jm.fastest", "jm.Move", "jm.Trajectory.eval", "jm.Plan.eval", "jm.sim.respond",
            "jm.hirdls.pretest", "jm.Shaper.band", "jm.out_of_domain"} <= set(api)
    missing = []
    for name, obj in api.items():
        holder = api[EXAMPLE_ELSEWHERE[name]] if name in EXAMPLE_ELSEWHERE else obj
        if ">>>" not in (inspect.getdoc(holder) or ""):
            missing.append(name)
    assert not missing, f"no >>> example in the docstrings of {missing}"


def test_the_docstring_examples_hold():
    """Every docstring example of the public API and of the modules
    themselves, run by doctest as a user would at a prompt after `import
    jm` and `import numpy as np`: what each shows is what it gives."""
    finder = doctest.DocTestFinder(recurse=False)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    objects = [("jm", jm), ("jm.sim", jm.sim), ("jm.hirdls", jm.hirdls), *public_api()]
    ran = 0
    for name, obj in objects:
        for test in finder.find(obj, name, module=False, globs={"jm": jm, "np": np}):
            if test.examples:
                runner.run(test)
                ran += 1
    result = runner.summarize(verbose=False)
    assert result.failed == 0, f"{result.failed} of {result.attempted} docstring examples failed (above)"
    assert ran >= 30, ran
