#!/usr/bin/python3
"""Cold start of `shadelab render`, two ways: the whole process (spawn to exit, as a shell sees it)
and spawn to the PNG written (the moment the kernel reports the whole file in place under its name,
through inotify: renamed there from the temporary file it was written and synced in). The second is shorter by what runs after the PNG: Vulkan's teardown and the process's exit.
Each round runs shadelab, then `vulkaninfo --summary` (Vulkan's own start, the floor of any Vulkan
program here), so that both see the same moment of a noisy machine.

Usage: cold_start.py [--runs N] [--warmup N] SHADELAB [render options but --output...]"""
import argparse
import ctypes
import os
import select
import shutil
import statistics
import struct
import subprocess
import sys
import tempfile
import time

IN_CLOSE_WRITE = 0x00000008
IN_MOVED_TO = 0x00000080  # shadelab writes a temporary file and renames it over the PNG
libc = ctypes.CDLL(None, use_errno=True)


def now_ms():
    return time.clock_gettime(time.CLOCK_MONOTONIC) * 1e3


def run_render(command, folder, png):
    """(process ms, PNG-written ms) of one run; the PNG's time is None if it was not seen written."""
    fd = libc.inotify_init1(os.O_NONBLOCK | os.O_CLOEXEC)
    if fd < 0 or libc.inotify_add_watch(fd, folder.encode(), IN_CLOSE_WRITE | IN_MOVED_TO) < 0:
        sys.exit("cold_start.py: inotify: " + os.strerror(ctypes.get_errno()))
    try:
        start = now_ms()
        errors = tempfile.TemporaryFile()  # a file, not a pipe: a chatty child never blocks on it
        child = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=errors)
        exited = os.pidfd_open(child.pid)  # readable once the child ends: no polling beside it
        written = None
        try:
            while True:
                ready, _, _ = select.select([fd, exited], [], [])
                if fd in ready:
                    t = now_ms()
                    data = os.read(fd, 65536)
                    offset = 0
                    while offset < len(data):  # struct inotify_event: wd, mask, cookie, len, then the name
                        _, mask, _, length = struct.unpack_from("iIII", data, offset)
                        name = data[offset + 16:offset + 16 + length].rstrip(b"\0").decode()
                        if mask & (IN_CLOSE_WRITE | IN_MOVED_TO) and name == os.path.basename(png) and written is None:
                            written = t - start
                        offset += 16 + length
                elif exited in ready:
                    break
        finally:
            os.close(exited)
        child.wait()
        total = now_ms() - start
        if child.returncode != 0:
            errors.seek(0)
            sys.exit("cold_start.py: %s exited %d: %s" % (command[0], child.returncode, errors.read().decode().strip()))
        errors.close()
        return total, written
    finally:
        os.close(fd)


def run_plain(command):
    start = now_ms()
    subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    return now_ms() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=10)
    parser.add_argument("--warmup", type=int, default=2)
    parser.add_argument("shadelab")
    parser.add_argument("options", nargs=argparse.REMAINDER)
    args = parser.parse_args()
    if shutil.which("vulkaninfo") is None:
        sys.exit("cold_start.py: vulkaninfo not found (apt-get install vulkan-tools)")
    with tempfile.TemporaryDirectory() as folder:
        png = os.path.join(folder, "cold.png")
        command = [args.shadelab, "render", *args.options, "--output", png]
        process, written, floor = [], [], []
        for i in range(args.warmup + args.runs):
            total, closed = run_render(command, folder, png)
            vulkan = run_plain(["vulkaninfo", "--summary"])
            if i >= args.warmup:
                process.append(total)
                written.append(closed)
                floor.append(vulkan)
        if None in written:
            sys.exit("cold_start.py: the PNG was not seen written in every run")
    for name, values in (("render, spawn to exit", process), ("render, spawn to PNG written", written),
                         ("vulkaninfo --summary", floor)):
        print("%-30s median %7.1f ms   min %7.1f   max %7.1f   (%d runs)" %
              (name, statistics.median(values), min(values), max(values), len(values)))


if __name__ == "__main__":
    main()
