#!/usr/bin/python3
"""`cmake --install` into a temporary prefix puts each file where it belongs, and each works from there:
bin/shadelab (its --version is the project's), the chart scripts in share/shadelab/, the bash completion
in share/bash-completion/completions/shadelab (it registers _shadelab), and, where help2man was found at
configure time, share/man/man1/shadelab.1, which names every command and every option that each
command's --help lists. Usage: test_install.py CMAKE BUILD_DIR VERSION MAN_PAGE(ON|OFF)"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from doc_options import COMMANDS, help_options  # noqa: E402


def main():
    cmake, build, version, man_page = sys.argv[1:5]
    errors = []
    work = tempfile.mkdtemp(prefix="shadelab-install-")
    try:
        prefix = os.path.join(work, "prefix")
        run = subprocess.run([cmake, "--install", build, "--prefix", prefix], capture_output=True, text=True)
        if run.returncode != 0:
            print(run.stdout + run.stderr)
            return 1
        binary = os.path.join(prefix, "bin", "shadelab")
        out = subprocess.run([binary, "--version"], capture_output=True, text=True)
        if out.returncode != 0 or out.stdout != f"shadelab {version}\n":
            errors.append(f"bin/shadelab --version: exit {out.returncode}, {out.stdout!r}; expected 'shadelab {version}'")
        for script in ["charts.py", "bench_chart.py"]:
            if not os.path.isfile(os.path.join(prefix, "share", "shadelab", script)):
                errors.append(f"share/shadelab/{script}: not installed")

        completion = os.path.join(prefix, "share", "bash-completion", "completions", "shadelab")
        registered = subprocess.run(["bash", "-c", 'source "$1" && complete -p shadelab', "bash", completion],
                                    capture_output=True, text=True)
        if registered.stdout.strip() != "complete -F _shadelab shadelab":
            errors.append(f"share/bash-completion/completions/shadelab: {registered.stdout.strip() or registered.stderr.strip()}")

        page = os.path.join(prefix, "share", "man", "man1", "shadelab.1")
        if man_page == "ON":
            if not os.path.isfile(page):
                errors.append("share/man/man1/shadelab.1: not installed")
            else:
                with open(page, encoding="utf-8") as f:
                    roff = f.read()
                # The words as the reader sees them: no comments or macros (".B shadelab" is "shadelab"),
                # lines joined, \- a dash, and no font changes (\fB, \fI, \fR) or italic corrections.
                text = " ".join(re.sub(r"^\.[A-Za-z]+ ?", "", line) for line in roff.split("\n") if not line.startswith('.\\"'))
                text = re.sub(r"\\f[BIRP]|\\[,/]", "", text).replace("\\-", "-")
                if not re.search(rf'^\.TH SHADELAB "1" .*"shadelab {re.escape(version)}"', roff, re.M):
                    errors.append(f"shadelab.1: no .TH line for shadelab {version}")
                for command in COMMANDS:
                    if not re.search(rf"shadelab {command}\b", text):
                        errors.append(f"shadelab.1: no usage of `shadelab {command}`")
                    for option in help_options(binary, command):
                        if not re.search(rf"(?<![\w-]){re.escape(option)}(?![\w-])", text):
                            errors.append(f"shadelab.1: `{command} --help` lists {option}, which the page does not")
                if shutil.which("man"):
                    shown = subprocess.run(["man", "-l", "-P", "cat", page], capture_output=True, text=True,
                                           env=dict(os.environ, MANWIDTH="100"))
                    if shown.returncode != 0 or "SHADELAB(1)" not in shown.stdout:
                        errors.append(f"man -l shadelab.1: exit {shown.returncode}: {shown.stderr.strip()}")
        elif os.path.exists(page):
            errors.append("shadelab.1 installed though help2man was not found at configure time")
        else:
            print("no man page: help2man was not found at configure time")
    finally:
        shutil.rmtree(work)
    for e in errors:
        print(e)
    if errors:
        return 1
    print(f"installed: bin/shadelab {version}, the chart scripts, the bash completion"
          + (", and shadelab(1) with every option" if man_page == "ON" else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
