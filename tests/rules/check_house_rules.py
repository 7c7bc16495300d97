#!/usr/bin/env python3
"""The rules of the house, checked (docs/architecture.md, "Rules of the house").

1. libcore is pure computation: no DDS, threads, clocks or console I/O. A libcore file that
   includes a header of Fast DDS, of the generated IDL types or of services/, a threading or
   clock header, or <iostream>, or names std::thread, std::chrono, std::cout ..., fails.
2. Layering: a libcore module includes only its own headers and those of the modules listed
   before it in libcore/CMakeLists.txt (add_subdirectory order), never a later one.
3. libcore's build files link no DDS library.
4. The DDS layer lives in one place: outside services/dds no service, tool or test includes a
   Fast DDS header (they use helix_dds and the generated types).

Prints every violation as `file:line: rule: what` and exits 1 when there is any.
Usage: check_house_rules.py [--root DIR]   (DIR defaults to the repository)
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]

FORBIDDEN_HEADERS = {
    "thread": "threads", "mutex": "threads", "shared_mutex": "threads",
    "condition_variable": "threads", "future": "threads", "atomic": "threads",
    "semaphore": "threads", "barrier": "threads", "latch": "threads", "stop_token": "threads",
    "pthread.h": "threads", "chrono": "clocks", "ctime": "clocks", "time.h": "clocks",
    "sys/time.h": "clocks", "iostream": "console I/O",
}
FORBIDDEN_PREFIXES = {
    "fastdds/": "DDS", "fastrtps/": "DDS", "fastcdr/": "DDS", "helix_dds/": "DDS",
    "dds/": "DDS", "idl/": "generated IDL types", "services/": "services",
    "convert/": "services",
}
FORBIDDEN_NAMES = [
    (re.compile(r"\bstd::(thread|jthread|mutex|lock_guard|unique_lock|async|atomic)\b"), "threads"),
    (re.compile(r"\bstd::chrono\b|\b(clock_gettime|gettimeofday)\s*\("), "clocks"),
    (re.compile(r"\bstd::(cout|cerr|clog)\b|\b(printf|puts)\s*\("), "console I/O"),
]
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def modules_in_order(libcore):
    text = (libcore / "CMakeLists.txt").read_text()
    return re.findall(r"^\s*add_subdirectory\((\w+)\)", text, re.M)


def strip_comments(line):
    return line.split("//", 1)[0]


def main():
    root = pathlib.Path(sys.argv[2]) if len(sys.argv) == 3 and sys.argv[1] == "--root" else ROOT
    libcore = root / "libcore"
    order = modules_in_order(libcore)
    rank = {m: i for i, m in enumerate(order)}
    problems = []
    for path in sorted(libcore.rglob("*")):
        if path.suffix not in (".hpp", ".cpp", ".h", ".cc"):
            continue
        rel = path.relative_to(root)
        module = path.relative_to(libcore).parts[0]
        if module not in rank:
            problems.append(f"{rel}:1: layering: module '{module}' is not listed in "
                            "libcore/CMakeLists.txt")
            continue
        for n, raw in enumerate(path.read_text().splitlines(), 1):
            m = INCLUDE.match(raw)
            if m:
                kind, header = m.groups()
                what = FORBIDDEN_HEADERS.get(header)
                if what:
                    problems.append(f"{rel}:{n}: purity: #include <{header}> ({what})")
                for prefix, what in FORBIDDEN_PREFIXES.items():
                    if header.startswith(prefix):
                        problems.append(f"{rel}:{n}: purity: #include {header} ({what})")
                if kind == '"' and "/" in header:
                    dep = header.split("/", 1)[0]
                    if dep in rank and rank[dep] > rank[module]:
                        problems.append(f"{rel}:{n}: layering: module '{module}' includes "
                                        f"'{header}' of the later module '{dep}'")
                continue
            code = strip_comments(raw)
            for pattern, what in FORBIDDEN_NAMES:
                hit = pattern.search(code)
                if hit:
                    problems.append(f"{rel}:{n}: purity: {hit.group(0)} ({what})")
    for cmake in sorted(libcore.rglob("CMakeLists.txt")):
        for n, raw in enumerate(cmake.read_text().splitlines(), 1):
            if re.search(r"\b(fastrtps|fastcdr|fastdds|helix_dds|helix_idl)\b",
                         strip_comments(raw.split("#", 1)[0])):
                problems.append(f"{cmake.relative_to(root)}:{n}: purity: links a DDS target")
    for folder in ("services", "tests"):
        for path in sorted((root / folder).rglob("*")):
            rel = path.relative_to(root)
            if path.suffix not in (".hpp", ".cpp", ".h", ".cc") or rel.parts[:2] == (
                    "services", "dds"):
                continue
            for n, raw in enumerate(path.read_text().splitlines(), 1):
                m = INCLUDE.match(raw)
                if m and m.group(2).startswith(("fastdds/", "fastrtps/", "fastcdr/")):
                    problems.append(f"{rel}:{n}: dds layer: #include {m.group(2)} outside "
                                    "services/dds")
    for p in problems:
        print(p)
    if problems:
        print(f"house rules: {len(problems)} violation(s)")
        return 1
    print(f"house rules: libcore ({len(order)} modules: {' < '.join(order)}) is pure and layered")
    return 0


if __name__ == "__main__":
    sys.exit(main())
