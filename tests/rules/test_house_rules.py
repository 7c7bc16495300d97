#!/usr/bin/env python3
"""The house-rules checker can fail: a libcore built to break each rule once is rejected with
one line per violation, and the same tree without them passes."""
import pathlib
import subprocess
import sys
import tempfile

CHECKER = pathlib.Path(__file__).resolve().with_name("check_house_rules.py")

BAD = """#include <chrono>
#include <iostream>
#include <thread>

#include "beta/later.hpp"
#include "fastdds/dds/domain/DomainParticipant.hpp"
#include "helix_dds/participant.hpp"

void f() {
  std::cout << "x";
  const auto t = std::chrono::steady_clock::now();
  std::thread worker([] {});
}
"""
EXPECTED = [
    "libcore/alpha/bad.cpp:1: purity: #include <chrono> (clocks)",
    "libcore/alpha/bad.cpp:2: purity: #include <iostream> (console I/O)",
    "libcore/alpha/bad.cpp:3: purity: #include <thread> (threads)",
    "libcore/alpha/bad.cpp:5: layering: module 'alpha' includes 'beta/later.hpp' of the later "
    "module 'beta'",
    "libcore/alpha/bad.cpp:6: purity: #include fastdds/dds/domain/DomainParticipant.hpp (DDS)",
    "libcore/alpha/bad.cpp:7: purity: #include helix_dds/participant.hpp (DDS)",
    "libcore/alpha/bad.cpp:10: purity: std::cout (console I/O)",
    "libcore/alpha/bad.cpp:11: purity: std::chrono (clocks)",
    "libcore/alpha/bad.cpp:12: purity: std::thread (threads)",
    "libcore/alpha/CMakeLists.txt:2: purity: links a DDS target",
    "services/tool/main.cpp:1: dds layer: #include fastdds/dds/publisher/DataWriter.hpp outside "
    "services/dds",
]


def make_tree(root, bad):
    lib = root / "libcore"
    (lib / "alpha").mkdir(parents=True)
    (lib / "beta").mkdir()
    (lib / "CMakeLists.txt").write_text("add_subdirectory(alpha)\nadd_subdirectory(beta)\n")
    link = "fastrtps" if bad else "beta"
    (lib / "alpha" / "CMakeLists.txt").write_text(
        f"add_library(alpha STATIC bad.cpp)\ntarget_link_libraries(alpha PUBLIC {link})\n")
    (lib / "alpha" / "bad.cpp").write_text(BAD if bad else "#include <cmath>\nvoid f() {}\n")
    (root / "services" / "tool").mkdir(parents=True)
    (root / "services" / "dds").mkdir()
    (root / "tests").mkdir()
    dds = "#include <fastdds/dds/publisher/DataWriter.hpp>\n"
    (root / "services" / "dds" / "layer.cpp").write_text(dds)
    (root / "services" / "tool" / "main.cpp").write_text(dds if bad else "int main() {}\n")
    (lib / "beta" / "later.hpp").write_text(
        '#pragma once\n#include "alpha/ok.hpp"\n// std::cout in a comment is fine.\n')


def run(root):
    return subprocess.run([sys.executable, str(CHECKER), "--root", str(root)],
                          capture_output=True, text=True)


def main():
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        bad_root = pathlib.Path(tmp) / "bad"
        make_tree(bad_root, bad=True)
        r = run(bad_root)
        lines = r.stdout.splitlines()
        if r.returncode != 1:
            failures.append(f"bad tree: exit {r.returncode}, expected 1")
        for line in EXPECTED:
            if line not in lines:
                failures.append(f"bad tree: missing '{line}'")
        if len(lines) != len(EXPECTED) + 1:
            failures.append(f"bad tree: {len(lines) - 1} lines, expected {len(EXPECTED)}")
        good_root = pathlib.Path(tmp) / "good"
        make_tree(good_root, bad=False)
        r = run(good_root)
        if r.returncode != 0:
            failures.append(f"clean tree rejected: {r.stdout}")
    for f in failures:
        print(f)
    print("house-rules checker self-test:", "FAILED" if failures else "passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
