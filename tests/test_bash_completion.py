#!/usr/bin/python3
"""The bash completion file, sourced in bash and asked as bash asks it (COMP_WORDS, COMP_CWORD, then
_shadelab), offers: the commands that `shadelab --help` lists; after a dash, every option of each
command as `shadelab COMMAND --help` lists it (read by doc_options.py's own parser); the values of the
options that have them; file names for a file option and for a scene; nothing for a number.
Usage: test_bash_completion.py SHADELAB COMPLETION_FILE SCRATCH_DIR"""
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from doc_options import COMMANDS, help_options  # noqa: E402

ASK = """source "$1"; shift
COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1))
_shadelab
printf '%s\\n' "${COMPREPLY[@]}"
"""


def offered(completion, *words):
    """What the completion offers for the command line `words`, the last one being completed."""
    out = subprocess.run(["bash", "-c", ASK, "ask", completion, *words], capture_output=True, text=True, check=True)
    return {w for w in out.stdout.split("\n") if w}


def main():
    shadelab, completion, scratch = sys.argv[1:4]
    errors = []

    def expect(words, want):
        got = offered(completion, *words)
        if got != set(want):
            errors.append(f"{' '.join(words)!r}: offered {sorted(got)}, expected {sorted(want)}")

    registered = subprocess.run(["bash", "-c", 'source "$1"; complete -p shadelab', "ask", completion],
                                capture_output=True, text=True).stdout.strip()
    if registered != "complete -F _shadelab shadelab":
        errors.append(f"complete -p shadelab: {registered!r}")

    top = subprocess.run([shadelab, "--help"], capture_output=True, text=True, check=True).stdout
    commands = [line.split()[0] for line in top.split("\nSubcommands:\n", 1)[1].split("\n") if line.startswith("  ")]
    if sorted(commands) != sorted(COMMANDS):
        errors.append(f"shadelab --help lists {commands}, the docs test knows {COMMANDS}")
    expect(["shadelab", ""], commands)
    expect(["shadelab", "re"], ["render"])
    expect(["shadelab", "--ver"], ["--version"])
    for command in commands:
        expect(["shadelab", command, "-"], help_options(shadelab, command))
        # After another option and its value too.
        expect(["shadelab", command, "--device", "0", "--"], {o for o in help_options(shadelab, command) if o.startswith("--")})

    expect(["shadelab", "render", "--encoding", ""], ["linear", "srgb"])
    expect(["shadelab", "render", "--shading", "b"], ["blinn-phong"])
    expect(["shadelab", "view", "--term", ""], ["full", "ambient", "diffuse", "specular"])
    expect(["shadelab", "bench", "--target", ""], ["unorm8", "float"])
    expect(["shadelab", "render", "--frames", ""], [])
    expect(["shadelab", "compare", "--target-error", ""], [])

    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
    for name in ["scene.json", "shot.png"]:
        open(os.path.join(scratch, name), "w").close()
    expect(["shadelab", "render", os.path.join(scratch, "sc")], [os.path.join(scratch, "scene.json")])
    expect(["shadelab", "render", "-o", os.path.join(scratch, "sh")], [os.path.join(scratch, "shot.png")])
    expect(["shadelab", "view", "--screenshot", os.path.join(scratch, "s")],
           [os.path.join(scratch, "scene.json"), os.path.join(scratch, "shot.png")])
    expect(["shadelab", "bench", os.path.join(scratch, "s")], [])  # bench takes no positionals

    for e in errors:
        print(e)
    if errors:
        return 1
    print(f"the completion offers {', '.join(commands)}, each one's options, and their values")
    return 0


if __name__ == "__main__":
    sys.exit(main())
