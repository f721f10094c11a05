#!/usr/bin/env python3
"""Worst-case stack depth of the firmware image from GCC's -fcallgraph-info=su output.

Each .ci file (VCG graph, one per translation unit) lists functions with their own frame size
and their call edges. The deepest path from each root is own frame + deepest callee, over the
whole program's call graph. Calls through function pointers (GCC's "__indirect_call") are the
scheduler's task calls: they are charged the deepest of the task functions (`*_task`).
Functions without a frame size (library code such as memset or libgcc helpers) count as zero,
so the figure is a lower bound on those paths: the painted-stack high-water mark printed by
`make target-run` is the measured counterpart.

usage: stack_report.py OBJ_DIR [--top N]
"""
import os
import re
import sys

NODE = re.compile(r'node: \{ title: "([^"]+)" label: "([^"]*)"')
EDGE = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
FRAME = re.compile(r'\\n(\d+) bytes \((static|dynamic|dynamic,bounded)\)')


def load(obj_dir):
    frame, label, kind, edges = {}, {}, {}, {}
    for root, _, files in os.walk(obj_dir):
        for name in files:
            if not name.endswith('.ci') or 'heap_check_negative' in root:
                continue
            text = open(os.path.join(root, name)).read()
            for title, lab in NODE.findall(text):
                key = title.split(':')[-1]  # static functions are prefixed with their file
                m = FRAME.search(lab)
                if m:
                    frame[key] = int(m.group(1))
                    kind[key] = m.group(2)
                label.setdefault(key, lab.split('\\n')[0])
            for src, dst in EDGE.findall(text):
                edges.setdefault(src.split(':')[-1], set()).add(dst.split(':')[-1])
    return frame, label, kind, edges


def main():
    obj_dir = sys.argv[1]
    top = int(sys.argv[sys.argv.index('--top') + 1]) if '--top' in sys.argv else 8
    frame, label, kind, edges = load(obj_dir)
    tasks = [f for f in frame if re.search(r'_task[A-Za-z]*Ev$', f)]
    memo, cyclic = {}, set()

    def depth(f, stack=()):
        if f in memo:
            return memo[f]
        if f in stack:
            cyclic.add(f)
            return 0, [f]
        callees = set(edges.get(f, ()))
        if '__indirect_call' in callees:
            callees.discard('__indirect_call')
            callees.update(tasks)
        best, path = 0, []
        for c in callees:
            d, p = depth(c, stack + (f,))
            if d > best:
                best, path = d, p
        memo[f] = (frame.get(f, 0) + best, [f] + path)
        return memo[f]

    roots = [f for f in ('reset_continue', 'SysTick_Handler', 'HardFault_Handler') if f in label]
    print('deepest call paths (bytes of stack, own frames summed):')
    for r in roots:
        d, path = depth(r)
        print(f'  {d:6d}  {label.get(r, r)}')
        for f in path[1:]:
            print(f'            -> {label.get(f, f)} ({frame.get(f, 0)} B)')
    dynamic = [f for f in kind if kind[f] != 'static']
    if dynamic:
        print('functions with dynamic stack frames (alloca/VLA):', ', '.join(label[f] for f in dynamic))
    if cyclic:
        print('recursion found (depth unbounded):', ', '.join(label.get(f, f) for f in cyclic))
    print(f'largest own frames (top {top}):')
    for f in sorted(frame, key=frame.get, reverse=True)[:top]:
        print(f'  {frame[f]:6d}  {label.get(f, f)}')
    return 1 if cyclic or dynamic else 0


if __name__ == '__main__':
    sys.exit(main())
