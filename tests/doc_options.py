#!/usr/bin/python3
"""Each command's `--help` and its page agree, both ways: every option that `shadelab CMD --help` lists
is a row of the Options table in docs/CMD.md, every option that table documents is in `--help`, and the
page's synopsis names no option that `--help` does not. Usage: doc_options.py SHADELAB SOURCE_DIR"""
import os
import re
import subprocess
import sys

COMMANDS = ["render", "view", "compare", "bench"]
OPTION = re.compile(r"(?<![\w-])--?[A-Za-z][\w-]*")


def help_options(shadelab, command):
    """The options of CLI11's help: each line under "Options:" that starts with a dash."""
    out = subprocess.run([shadelab, command, "--help"], capture_output=True, text=True, check=True).stdout
    options, inside = set(), False
    for line in out.split("\n"):
        if line.endswith(":") and not line.startswith(" "):
            inside = line == "Options:"
            continue
        m = re.match(r"  (-\S*)", line)
        if inside and m:
            # "-o,--output TEXT=shadelab.png": the names before the type.
            options |= set(OPTION.findall(m.group(1).split("=")[0]))
    return options


def page_options(text):
    """The options in the first column of the "## Options" table, and those in the first code block."""
    section = text.split("\n## Options\n", 1)
    if len(section) < 2:
        return None, None
    table = section[1].split("\n## ", 1)[0]
    rows = set()
    for line in table.split("\n"):
        if line.startswith("| ") and not line.startswith("| option "):
            rows |= set(OPTION.findall(line.split("|")[1]))
    synopsis = text.split("```", 2)[1] if text.count("```") >= 2 else ""
    return rows, set(OPTION.findall(synopsis))


def main():
    shadelab, root = sys.argv[1], sys.argv[2]
    errors = []
    for command in COMMANDS:
        page = os.path.join("docs", command + ".md")
        with open(os.path.join(root, page), encoding="utf-8") as f:
            rows, synopsis = page_options(f.read())
        if rows is None:
            errors.append(f"{page}: no \"## Options\" section")
            continue
        listed = help_options(shadelab, command)
        errors += [f"{page}: `{command} --help` lists {o}, which its Options table does not" for o in sorted(listed - rows)]
        errors += [f"{page}: its Options table documents {o}, which `{command} --help` does not list" for o in sorted(rows - listed)]
        errors += [f"{page}: its synopsis names {o}, which `{command} --help` does not list" for o in sorted(synopsis - listed)]
    for e in errors:
        print(e)
    if errors:
        return 1
    print(f"{', '.join(COMMANDS)}: --help and the pages agree")
    return 0


if __name__ == "__main__":
    sys.exit(main())
