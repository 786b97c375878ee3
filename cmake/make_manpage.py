#!/usr/bin/env python3
"""Writes the man page slerpviz.1 from the program's own help, so that the two cannot drift.

usage: make_manpage.py EXE README OUT (OUT ending in .gz: compressed as Debian wants, with no
date or name in it, so that two builds give the same bytes)

NAME and the version come from `EXE --version`; SYNOPSIS is the command lines of `EXE --help`
(each within 80 columns), DESCRIPTION what that help says of each; each word of that help that
`EXE help WORD` accepts is a command, and gets a section made of its help, the option lines as a
list. EXIT STATUS is README's table of exit codes (its "### Exit codes" section), merged by code. No list of commands is kept here: the program is the one that knows them. FILES and
ENVIRONMENT say where the data and the font come from (src/io/data_dir.hpp,
src/render/font_lookup.hpp).
"""
import gzip
import os
import re
import subprocess
import sys


def run(*args):
    r = subprocess.run(args, capture_output=True, text=True, timeout=30)
    return r.returncode, r.stdout


def roff(text):
    """Plain text as roff: backslashes escaped, no line read as a request, hyphens kept."""
    text = text.replace("\\", "\\e").replace("-", "\\-")
    return "\n".join("\\&" + l if l.startswith((".", "'")) else l for l in text.split("\n"))


def preformatted(text):
    return ".nf\n" + roff(text.rstrip("\n")) + "\n.fi\n"


def paragraph(lines):
    """Lines of prose, filled, each starting a line of its own."""
    return "\n.br\n".join(roff(l) for l in lines if l.strip())


# An option line of CLI11's help: two spaces, a flag, then (after two or more spaces) its text.
OPTION = re.compile(r"^  (-\S.*?)(?:\s{2,}(\S.*))?$")
CONTINUATION = re.compile(r"^\s{4,}(\S.*)$")


def command_section(name, text):
    out = [".SS " + roff(name)]
    prose = []
    in_options = False
    for line in text.rstrip("\n").split("\n"):
        if not in_options:
            if re.match(r"^\S.*:\s*$", line) and line.strip().lower().startswith("options"):
                if prose:
                    out.append(paragraph(prose))
                    prose = []
                in_options = True
                continue
            prose.append(line)
            continue
        m = OPTION.match(line)
        c = CONTINUATION.match(line)
        if m:
            out.append(".TP\n.B " + roff(m.group(1).strip()))
            if m.group(2):
                out.append(roff(m.group(2)))
        elif c and len(out) > 1:
            out.append(roff(c.group(1)))
        elif line.strip():
            out.append(".PP\n" + roff(line.strip()))
    if prose:
        out.append(paragraph(prose))
    return "\n".join(out) + "\n"


# A command line of the help's overview: "usage: slerpviz render [options]    what it does".
USAGE = re.compile(r"^(?:usage:)?\s*(slerpviz(?: \S+)*?(?: \[[^]]*\])*)(?:\s{2,}(\S.*))?$")


def synopsis_and_description(overview):
    """The command lines as the SYNOPSIS, what each does as the DESCRIPTION's list; the other
    lines of the overview (how to get a command's options) close the DESCRIPTION."""
    synopsis, items, rest = [], [], []
    for line in overview.rstrip("\n").split("\n"):
        m = USAGE.match(line)
        if m and line.strip():
            synopsis.append(m.group(1))
            if m.group(2):
                items.append((m.group(1), m.group(2)))
        elif line.strip():
            rest.append(line.strip())
    syn = "\n.br\n".join(".B " + roff(s) if " " not in s else roff(s) for s in synopsis)
    desc = [".TP\n" + roff(cmd) + "\n" + roff(text) for cmd, text in items]
    if rest:
        desc.append(".PP\n" + paragraph(rest))
    return syn, "\n".join(desc)


def markdown_text(cell):
    """A README table cell as plain text: links to their words, code marks dropped."""
    cell = re.sub(r"\[([^]]*)\]\([^)]*\)", r"\1", cell)
    return cell.replace("`", "").replace("**", "").strip()


def exit_status(readme):
    """README's exit code table, one entry a code (its "… also" rows joined to the first)."""
    text = open(readme, encoding="utf-8").read()
    start = text.find("\n### Exit codes\n")
    if start < 0:
        sys.exit("make_manpage: README has no '### Exit codes' section")
    section = text[start + 1:].split("\n#", 1)[0]
    codes = {}
    for line in section.split("\n"):
        m = re.match(r"^\| (\d+) \| (.*) \|$", line)
        if m:
            meaning = markdown_text(m.group(2))
            if m.group(1) in codes:
                codes[m.group(1)] += "; " + re.sub(r"^… also ", "also ", meaning)
            else:
                codes[m.group(1)] = meaning
    if not codes:
        sys.exit("make_manpage: README's Exit codes section has no table")
    return "\n".join(".TP\n.B " + c + "\n" + roff(codes[c]) for c in sorted(codes, key=int))


def commands(exe, overview):
    found = []
    words = re.findall(r"\b[a-z][a-z-]*\b", overview)
    for w in dict.fromkeys(words):
        rc, text = run(exe, "help", w)
        if rc == 0 and text.strip() and text != overview:
            found.append((w, text))
    return found


def main():
    exe, readme, out = sys.argv[1], sys.argv[2], sys.argv[3]
    rc, version = run(exe, "--version")
    rc2, overview = run(exe, "--help")
    if rc != 0 or rc2 != 0 or not overview.strip():
        sys.exit(f"make_manpage: {exe} --version / --help failed")
    version = version.strip()
    page = [
        f'.TH SLERPVIZ 1 "" "{roff(version)}" "User Commands"',
        ".SH NAME",
        "slerpviz \\- the interpolation of rotations shown: SLERP vs LERP, a window and a headless renderer",
    ]
    synopsis, description = synopsis_and_description(overview)
    page += [".SH SYNOPSIS", synopsis, ".SH DESCRIPTION", description, ".SH COMMANDS"]
    page += [command_section(name, text) for name, text in commands(exe, overview)]
    page += [
        ".SH FILES",
        ".TP",
        ".I ../share/slerpviz/",
        "beside the folder of the executable (for example /usr/share/slerpviz/): shaders/, the default",
        "model airplane.obj and the lessons, lessons/*.json (open one with \\-\\-scene or \\-\\-deck).",
        "A copy that was never installed uses its source tree's shaders/ and assets/.",
        ".SH ENVIRONMENT",
        ".TP",
        ".B SLERPVIZ_SHADER_DIR",
        "the folder of the shaders, instead of the installed one.",
        ".TP",
        ".B SLERPVIZ_ASSET_DIR",
        "the folder of the default model, instead of the installed one.",
        ".TP",
        ".B SLERPVIZ_FONT",
        "a TrueType font file to draw with, instead of DejaVu Sans found through fontconfig. With no",
        "usable font the window and render exit with 69.",
        ".SH EXIT STATUS",
        exit_status(readme),
        ".SH SEE ALSO",
        "The README (/usr/share/doc/slerpviz/README.md when installed from the package).",
    ]
    text = ("\n".join(page) + "\n").encode()
    with open(out + ".tmp", "wb") as f:
        if out.endswith(".gz"):
            with gzip.GzipFile(filename="", mode="wb", fileobj=f, mtime=0, compresslevel=9) as z:
                z.write(text)
        else:
            f.write(text)
    os.replace(out + ".tmp", out)


if __name__ == "__main__":
    main()
