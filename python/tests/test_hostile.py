"""The hostile corpus (tests/data/make-bad-inputs) through the module: every error case
raises, from cycleshade.load (a model) or cycleshade.field (a field), a FileError (an
OSError) whose message is one line naming the file and holding the case's TEXT. Each load
runs in a forked child, so that a reader that crashes fails its case, not the interpreter."""
import atexit
import os
import pathlib
import shutil
import signal
import subprocess
import tempfile

import pytest

import cycleshade as cs

SCRIPT = pathlib.Path(__file__).resolve().parents[2] / "tests" / "data" / "make-bad-inputs"


def corpus():
    """Writes the corpus into a fresh temporary folder; its error cases as (path, TEXT, field)."""
    folder = pathlib.Path(tempfile.mkdtemp(prefix="cycleshade-hostile-"))
    atexit.register(shutil.rmtree, folder, ignore_errors=True)
    subprocess.run(["bash", str(SCRIPT), str(folder)], check=True, timeout=300)
    cases = []
    for line in (folder / "manifest.tsv").read_text().splitlines():
        file, kind, text, *form = line.split("\t")
        if kind == "error":
            cases.append((folder / file, text, form == ["field"]))
    return cases


CASES = corpus()


def outcome(read, path):
    """read(path) in a forked child: ("returned", ""), (exception type name, message), or
    ("signal N", "") where the child was killed (SIGALRM after a minute)."""
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:
        os.close(r)
        signal.alarm(60)
        try:
            read(path)
            result = "returned\0"
        except BaseException as e:  # noqa: B036 -- everything, reported to the parent
            kind = "OSError " if isinstance(e, OSError) else ""
            result = f"{kind}{type(e).__name__}\0{e}"
        with os.fdopen(w, "wb") as pipe:
            pipe.write(result.encode("utf-8", "replace"))
        os._exit(0)
    os.close(w)
    with os.fdopen(r, "rb") as pipe:
        data = pipe.read().decode("utf-8", "replace")
    _, status = os.waitpid(pid, 0)
    if os.WIFSIGNALED(status):
        return f"signal {os.WTERMSIG(status)}", ""
    kind, _, message = data.partition("\0")
    return kind, message


@pytest.mark.parametrize("path, text, field", CASES,
                         ids=[f"{p.parent.name}/{p.name}" if p.parent.name in ("escape", "series") else p.name
                              for p, _, _ in CASES])
def test_error_case_raises_one_line_naming_the_file(path, text, field):
    kind, message = outcome(cs.field if field else cs.load, path)
    assert not kind.startswith("signal"), f"{path}: the reader was killed ({kind})"
    assert kind != "returned", f"{path}: read without an error"
    assert kind.startswith("OSError"), f"{path}: {kind}, not a FileError: {message}"
    assert "\n" not in message.strip(), f"one line: {message!r}"
    assert path.name in message, f"the message must name the file: {message}"
    assert text in message.replace(str(path), "").replace(path.name, ""), f"expected {text!r} in: {message}"


def test_the_corpus_has_every_error_case():
    # make-bad-inputs writes 143 error cases, and 4 more from occt-misc's parts.
    assert len(CASES) >= 143


def test_messages_name_the_keywords_that_change_them():
    """A reference out of the folder names the keyword that allows it, not the CLI flag."""
    path = next(p for p, _, _ in CASES if p.name == "buffer-up.gltf")
    kind, message = outcome(cs.load, path)
    assert kind.startswith("OSError"), message
    assert "give allow_external_files=True to read it" in message, message
    assert "--allow-external-files" not in message, message
    cs.load(path, allow_external_files=True)  # and it does
