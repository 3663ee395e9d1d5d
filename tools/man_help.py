#!/usr/bin/python3
"""shadelab's help laid out for help2man, which runs this in shadelab's place at build time
(CMakeLists.txt) to make the man page shadelab(1). `--version` is shadelab's own. `--help` is
`shadelab --help`, with each command's usage as an "or:" line of the synopsis, and its list of commands
as a Commands section, followed by a subsection for each: its description, positionals and options as
`shadelab COMMAND --help` prints them.
The program is $SHADELAB. Usage: SHADELAB=path/to/shadelab man_help.py --help|--version"""
import os
import subprocess
import sys


def run(*args):
    return subprocess.run([os.environ["SHADELAB"], *args], capture_output=True, text=True, check=True).stdout


def main():
    if sys.argv[1:] == ["--version"]:
        sys.stdout.write(run("--version"))
        return 0
    if sys.argv[1:] != ["--help"]:
        sys.exit("usage: SHADELAB=path/to/shadelab man_help.py --help|--version")
    top = run("--help").split("\n")
    commands = [line.split()[0] for line in top[top.index("Subcommands:") + 1:] if line.startswith("  ")]
    usages, sections = [], []
    for command in commands:
        lines = run(command, "--help").rstrip("\n").split("\n")
        usage = next(line for line in lines if line.startswith("Usage: "))
        usages.append("   or: " + usage[len("Usage: "):])
        # help2man makes "NAME:" followed by an indented line a subsection; "Options:" would start its
        # own OPTIONS section, so the command's headings go and its lines stay indented under it.
        # The description is a paragraph of its own (a blank line after it), so that help2man does not
        # run the first option into it.
        description = lines[0]
        body = [line for line in lines[1:] if line and line != usage and not line.endswith(":")]
        sections.append(f"{command}:\n  {description}\n\n" + "\n".join(body))
    out = []
    for line in top:
        # The list of commands opens the Commands section, and each command's subsection follows it.
        out.append("*Commands*" if line == "Subcommands:" else line)
        if line.startswith("Usage: "):
            out += usages
    out += ["\n\n".join(sections), ""]
    sys.stdout.write("\n".join(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
