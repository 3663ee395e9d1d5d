#!/usr/bin/python3
"""Every #include in src/ and shaders/ runs down the frame's path, or stays in its own layer:

    util, shaders  <  scene, mesh, image  <  gpu  <  render  <  shading, compare, bench, view  <  app

A file may include one of its own layer or of a layer below, never one above; a folder of src/ that is in
no layer, or a quoted include that names no file of the tree, is an error too. Usage:
include_layers.py SOURCE_DIR"""
import os
import re
import sys

LAYERS = [["util", "shaders"], ["scene", "mesh", "image"], ["gpu"], ["render"],
          ["shading", "compare", "bench", "view"], ["app"]]
RANK = {folder: rank for rank, folders in enumerate(LAYERS) for folder in folders}
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
SOURCES = (".h", ".hpp", ".cpp", ".glsl", ".vert", ".frag", ".comp")


def layers_text():
    return "; ".join(", ".join(folders) for folders in LAYERS)


def folder_of(root, includer_dir, name):
    """The folder (a key of RANK) that a quoted include names, as the compilers resolve it: beside the
    includer first, then src/ (the project's include root), then shaders/; None for no such file."""
    if os.path.isfile(os.path.join(includer_dir, name)):
        return os.path.basename(includer_dir)
    if os.path.isfile(os.path.join(root, "src", name)):
        return name.split("/")[0]
    if os.path.isfile(os.path.join(root, "shaders", name)):
        return "shaders"
    return None


def main():
    root = os.path.abspath(sys.argv[1])
    errors = []
    count = 0
    dirs = [os.path.join(root, "shaders")] if os.path.isdir(os.path.join(root, "shaders")) else []
    for d in sorted(os.listdir(os.path.join(root, "src"))):
        if not os.path.isdir(os.path.join(root, "src", d)):
            continue
        if d not in RANK:
            errors.append(f"src/{d}/: in no layer ({layers_text()}); add it to tests/include_layers.py and the README's layout")
            continue
        dirs.append(os.path.join(root, "src", d))
    for d in dirs:
        here = os.path.basename(d)
        for name in sorted(os.listdir(d)):
            path = os.path.join(d, name)
            if not name.endswith(SOURCES) or not os.path.isfile(path):
                continue
            where = os.path.relpath(path, root)
            with open(path, encoding="utf-8") as f:
                for number, line in enumerate(f, 1):
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    count += 1
                    target = folder_of(root, d, m.group(1))
                    if target is None:
                        errors.append(f"{where}:{number}: #include \"{m.group(1)}\": no such file in src/ or shaders/")
                    elif target not in RANK:
                        errors.append(f"{where}:{number}: #include \"{m.group(1)}\": src/{target}/ is in no layer")
                    elif RANK[target] > RANK[here]:
                        errors.append(f"{where}:{number}: #include \"{m.group(1)}\" runs up the layers, from {here} to "
                                      f"{target} ({layers_text()}, from the bottom up)")
    for e in errors:
        print(e)
    if errors:
        return 1
    print(f"{count} includes in {len(dirs)} folders, each down the layers or within its own")
    return 0


if __name__ == "__main__":
    sys.exit(main())
