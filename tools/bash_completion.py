#!/usr/bin/python3
"""Writes shadelab's bash completion from the program's own help: the commands from `shadelab --help`,
and each command's options from `shadelab COMMAND --help` (CLI11's layout). After an option that takes a
value, it offers the values the help lists (CLI11's `TEXT:{a,b}`, or a description that starts
`a | b | c`), file names for any other text, and nothing for a number; elsewhere a command's options
after a dash, else file names where the command takes positionals. Run at build time (CMakeLists.txt).
Usage: bash_completion.py SHADELAB OUTPUT"""
import re
import subprocess
import sys

# "  -o,--output TEXT=shadelab.png   PNG file to write", "  --frames INT:INT in [1 - 100000]=1": the
# names, the value's type and its choices (CLI::IsMember's), then two spaces or more and the description.
OPTION = re.compile(r"^  (-[^\s=]+)(?: ([A-Z]+)(?::\{([^}]*)\})?(?:\S| (?! ))*)?(?:\s{2,}(.*))?$")
CHOICES = re.compile(r"^([\w-]+(?: \| [\w-]+)+)(?:\s|$)")


def sections(text):
    """The lines under each "Name:" heading of a CLI11 help text, continuation lines joined to theirs."""
    out, name = {}, None
    for line in text.split("\n"):
        if line.endswith(":") and not line.startswith(" "):
            name = line[:-1]
            out[name] = []
        elif name and line.startswith("    ") and out[name]:
            out[name][-1] += "  " + line.strip()  # a description on the line below its option
        elif name and line.startswith("  "):
            out[name].append(line)
    return out


def help_text(shadelab, *args):
    return subprocess.run([shadelab, *args, "--help"], capture_output=True, text=True, check=True).stdout


def options(lines):
    """[(names, kind)], kind: None for a flag, a list of choices, "file" or "number"."""
    out = []
    for line in lines:
        m = OPTION.match(line)
        if not m:
            continue
        names = [n for n in m.group(1).split(",") if n.startswith("-")]
        kind = None
        if m.group(2):
            choices = CHOICES.match(m.group(4) or "")
            if m.group(3):
                kind = m.group(3).split(",")
            elif choices:
                kind = choices.group(1).split(" | ")
            else:
                kind = "file" if m.group(2) == "TEXT" else "number"
        out.append((names, kind))
    return out


def command_case(name, opts, positionals):
    words = " ".join(n for names, _ in opts for n in names)
    lines = [f"        {name})", '            case $prev in']
    for names, kind in opts:
        if kind is None:
            continue
        pattern = "|".join(names)
        if kind == "file":
            reply = 'compopt -o filenames 2>/dev/null; COMPREPLY=($(compgen -f -- "$cur"))'
        elif kind == "number":
            reply = "COMPREPLY=()"
        else:
            reply = f'COMPREPLY=($(compgen -W "{" ".join(kind)}" -- "$cur"))'
        lines.append(f"                {pattern}) {reply}; return ;;")
    lines.append("            esac")
    lines.append(f'            options="{words}"')
    lines.append(f"            positionals={1 if positionals else 0} ;;")
    return lines


def main():
    shadelab, output = sys.argv[1], sys.argv[2]
    top = sections(help_text(shadelab))
    commands = [line.split()[0] for line in top.get("Subcommands", [])]
    top_options = " ".join(n for names, _ in options(top.get("Options", [])) for n in names)
    if not commands:
        sys.exit(f"{shadelab} --help lists no commands")
    out = [
        "# bash completion for shadelab: its commands, their options, and the values of options that list them.",
        "# Made from the program's --help by tools/bash_completion.py at build time.",
        "_shadelab() {",
        '    local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]} command="" options positionals i',
        "    COMPREPLY=()",
        "    # The command is the first word after the program's own options, which take no values.",
        "    for ((i = 1; i < COMP_CWORD; i++)); do",
        '        [[ ${COMP_WORDS[i]} == -* ]] || { command=${COMP_WORDS[i]}; break; }',
        "    done",
        "    case $command in",
        '        "")',
        f'            [[ $cur == -* ]] && COMPREPLY=($(compgen -W "{top_options}" -- "$cur")) \\',
        f'                || COMPREPLY=($(compgen -W "{" ".join(commands)}" -- "$cur"))',
        "            return ;;",
    ]
    for command in commands:
        text = sections(help_text(shadelab, command))
        out += command_case(command, options(text.get("Options", [])), bool(text.get("Positionals")))
    out += [
        "        *) return ;;",
        "    esac",
        '    if [[ $cur == -* ]]; then',
        '        COMPREPLY=($(compgen -W "$options" -- "$cur"))',
        "    elif ((positionals)); then",
        '        compopt -o filenames 2>/dev/null; COMPREPLY=($(compgen -f -- "$cur"))',
        "    fi",
        "}",
        "complete -F _shadelab shadelab",
        "",
    ]
    with open(output, "w", encoding="utf-8") as f:
        f.write("\n".join(out))


if __name__ == "__main__":
    main()
