"""docs/getting-started.md, command by command: every bash block of the page runs as its comment
says, in a folder of its own holding the clone's files (so that what the page writes, out/ and
the ROS home, stays there), on the test's DDS domain:

* ``run``: to its end, exit 0;
* ``background``: kept running for the blocks after it, until the next block that is not in the
  background has ended; then Ctrl-C (SIGINT to its process group, as a terminal sends it) and
  exit 0; ``until "text"``: the next block starts once its output shows the text;
* ``interrupt on "text"``: Ctrl-C once its output shows the text, then exit 0;

and ``expect "text"``: its output holds the text."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import threading
import time
from pathlib import Path

from conftest import TOP

PAGE = TOP / "docs" / "getting-started.md"
BLOCK = re.compile(r"(?:<!-- test: (?P<how>[^>]*?) -->\n)?```bash\n(?P<code>.*?)```", re.S)
DIRECTIVE = re.compile(
    r'(?P<mode>run|background|interrupt)(?: (?:on|until) "(?P<on>[^"]+)")?'
    r'(?:, expect "(?P<expect>[^"]+)")?'
)
DEADLINE = 300.0
"""The longest a block may take to end or to show what it waits for [s]."""


def blocks() -> list[tuple[str, str | None, str | None, str]]:
    """The page's bash blocks in order: (mode, text waited on, text expected, code)."""
    found = []
    for m in BLOCK.finditer(PAGE.read_text()):
        assert m["how"], f"a bash block of {PAGE.name} has no test comment:\n{m['code']}"
        d = DIRECTIVE.fullmatch(m["how"])
        assert d, f"not a test comment: {m['how']!r}"
        found.append((d["mode"], d["on"], d["expect"], m["code"]))
    return found


class Shell:
    """One block in a bash of its own session, its output gathered as it comes."""

    def __init__(self, code: str, cwd: Path, env: dict) -> None:
        self.code, self.out = code, []
        self.proc = subprocess.Popen(
            ["bash", "-e", "-c", code], cwd=cwd, env=env, stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT, text=True, start_new_session=True,
        )  # fmt: skip
        self.reader = threading.Thread(target=lambda: self.out.extend(self.proc.stdout))
        self.reader.start()

    @property
    def text(self) -> str:
        return "".join(self.out)

    def shows(self, text: str) -> None:
        deadline = time.monotonic() + DEADLINE
        while text not in self.text:
            assert self.proc.poll() is None, f"ended before {text!r}:\n{self.code}\n{self.text}"
            assert time.monotonic() < deadline, f"no {text!r} in {DEADLINE} s:\n{self.text}"
            time.sleep(0.1)

    def interrupt(self) -> None:
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGINT)

    def ended(self) -> str:
        try:
            code = self.proc.wait(timeout=DEADLINE)
        except subprocess.TimeoutExpired:
            os.killpg(self.proc.pid, signal.SIGKILL)
            raise AssertionError(f"did not end:\n{self.code}\n{self.text}") from None
        self.reader.join()
        assert code == 0, f"exit {code}:\n{self.code}\n{self.text}"
        return self.text


def test_every_command_block_of_the_getting_started_page_runs(domain_id, tmp_path):
    here = tmp_path / "clone"
    here.mkdir()
    for entry in TOP.iterdir():
        if entry.name not in ("out", ".git"):
            (here / entry.name).symlink_to(entry)
    env = os.environ | {"ROS_DOMAIN_ID": str(domain_id), "ROS_HOME": str(tmp_path / "ros_home"),
                        "PYTHONUNBUFFERED": "1"}  # fmt: skip
    background: list[Shell] = []
    try:
        for mode, on, expect, code in blocks():
            shell = Shell(code, here, env)
            if mode == "background":
                background.append(shell)
                if on:
                    shell.shows(on)
                continue
            if mode == "interrupt":
                shell.shows(on)
                shell.interrupt()
            out = shell.ended()
            assert expect is None or expect in out, f"no {expect!r}:\n{code}\n{out}"
            for job in background:
                job.interrupt()
            while background:
                background.pop(0).ended()
    finally:
        for job in background:
            os.killpg(job.proc.pid, signal.SIGKILL)
    assert (here / "out" / "mybag" / "metadata.yaml").exists()
    assert (here / "out" / "mybag.png").stat().st_size > 0
    assert (here / "out" / "body.png").stat().st_size > 0
