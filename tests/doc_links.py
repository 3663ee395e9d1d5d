#!/usr/bin/python3
"""Every relative link in README.md and docs/*.md names a file that exists, and every #anchor a heading
of the page it points to, spelt as GitHub spells it; and the README's layout ("Where things are") names
each folder of the top level and of src/, and no folder that is not there. Usage: doc_links.py SOURCE_DIR"""
import fnmatch
import os
import re
import sys

LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")
FENCE = re.compile(r"^\s*(```|~~~)")


def lines_outside_code(text):
    fenced = False
    for line in text.split("\n"):
        if FENCE.match(line):
            fenced = not fenced
            continue
        if not fenced:
            yield line


def slug(heading):
    """GitHub's anchor for a heading: inline markup dropped, lower case, punctuation removed, spaces
    to hyphens."""
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", heading)
    text = text.replace("`", "").replace("*", "").lower()
    text = "".join(c for c in text if c.isalnum() or c in " -_")
    return text.replace(" ", "-")


def anchors(path):
    seen = {}
    out = set()
    with open(path, encoding="utf-8") as f:
        for line in lines_outside_code(f.read()):
            m = HEADING.match(line)
            if not m:
                continue
            s = slug(m.group(2))
            n = seen.get(s, 0)
            seen[s] = n + 1
            out.add(s if n == 0 else f"{s}-{n}")
    return out


def layout_errors(root, readme):
    """The folders the README's layout block names against those in the tree."""
    lines = readme.split("\n")
    try:
        start = lines.index("## Where things are")
    except ValueError:
        return ["README.md: no \"## Where things are\" section"]
    named = set()
    fenced = False
    for line in lines[start + 1:]:
        if FENCE.match(line):
            if fenced:
                break
            fenced = True
            continue
        if fenced:
            m = re.match(r"(\S+/)\s", line + " ")
            if m:
                named.add(m.group(1))
    # Output folders that .gitignore names at the top ("/build*/") are not part of the layout.
    ignored = []
    gitignore = os.path.join(root, ".gitignore")
    if os.path.exists(gitignore):
        with open(gitignore, encoding="utf-8") as f:
            ignored = [p.strip()[1:-1] for p in f if p.strip().startswith("/") and p.strip().endswith("/")]
    present = {d + "/" for d in os.listdir(root)
               if os.path.isdir(os.path.join(root, d)) and not d.startswith(".") and d != "src"
               and not any(fnmatch.fnmatch(d, p) for p in ignored)}
    present |= {"src/" + d + "/" for d in os.listdir(os.path.join(root, "src")) if os.path.isdir(os.path.join(root, "src", d))}
    errors = [f"README.md: the layout does not name {d}" for d in sorted(present - named)]
    errors += [f"README.md: the layout names {d}, which is not a folder here" for d in sorted(named - present)]
    return errors


def main():
    root = os.path.abspath(sys.argv[1])
    pages = [os.path.join(root, "README.md")]
    docs = os.path.join(root, "docs")
    pages += sorted(os.path.join(docs, p) for p in os.listdir(docs) if p.endswith(".md"))
    errors = []
    count = 0
    for page in pages:
        with open(page, encoding="utf-8") as f:
            text = f.read()
        for line in lines_outside_code(text):
            for target in LINK.findall(re.sub(r"`[^`]*`", "", line)):
                if re.match(r"[a-z]+:", target):
                    continue  # http:, https:, mailto:
                count += 1
                path, _, anchor = target.partition("#")
                file = os.path.normpath(os.path.join(os.path.dirname(page), path)) if path else page
                where = os.path.relpath(page, root)
                if not file.startswith(root + os.sep) and file != root:
                    errors.append(f"{where}: {target}: outside the source tree")
                elif not os.path.exists(file):
                    errors.append(f"{where}: {target}: no such file")
                elif anchor and (not file.endswith(".md") or anchor not in anchors(file)):
                    errors.append(f"{where}: {target}: no heading with that anchor")
    with open(pages[0], encoding="utf-8") as f:
        errors += layout_errors(root, f.read())
    for e in errors:
        print(e)
    if errors:
        return 1
    print(f"{count} relative links in {len(pages)} pages, every one resolves; the layout names every folder")
    return 0


if __name__ == "__main__":
    sys.exit(main())
