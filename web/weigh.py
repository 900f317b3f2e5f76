#!/usr/bin/env python3
"""Weighs a wasm module by crate and by function, from its name section.

    python3 web/weigh.py MODULE.wasm [--top N] [--json OUT.json]

MODULE is cargo's output before wasm-bindgen and wasm-opt (it still has its name section).
Each function's body is put to the crate its name begins with: a generic function goes to the
crate that defines it, whoever instantiates it (so an algorithm of pixelstep's instantiated for
egui's types is egui's, and egui's containers holding pixelstep's types are egui's); `<A as
B>::f` goes to A's crate. "copies" counts how many bodies share one name once the generic
arguments and the hash are dropped: the monomorphic copies. The data segments are weighed as
one line (fonts, strings, tables). Sizes are of this module; wasm-opt shrinks each part by
roughly the same share, so the ranking and the shares carry over.
"""

import json
import re
import sys
import zlib
from collections import defaultdict


def uleb(b, i):
    """Reads an unsigned LEB128 at b[i]; returns (value, next index)."""
    result = shift = 0
    while True:
        byte = b[i]
        i += 1
        result |= (byte & 0x7F) << shift
        if byte < 0x80:
            return result, i
        shift += 7


def sections(b):
    if b[:4] != b"\0asm":
        raise SystemExit("weigh: not a wasm module")
    i = 8
    while i < len(b):
        sid = b[i]
        size, i = uleb(b, i + 1)
        yield sid, b[i : i + size]
        i += size


def imported_functions(body):
    count, i = uleb(body, 0)
    funcs = 0
    for _ in range(count):
        for _ in range(2):  # module name, field name
            n, i = uleb(body, i)
            i += n
        kind = body[i]
        i += 1
        if kind == 0:  # function: type index
            _, i = uleb(body, i)
            funcs += 1
        elif kind == 1:  # table: reftype, limits
            i += 1
            flags = body[i]
            _, i = uleb(body, i + 1)
            if flags & 1:
                _, i = uleb(body, i)
        elif kind == 2:  # memory: limits
            flags = body[i]
            _, i = uleb(body, i + 1)
            if flags & 1:
                _, i = uleb(body, i)
        elif kind == 3:  # global: valtype, mutability
            i += 2
        else:
            raise SystemExit(f"weigh: unknown import kind {kind}")
    return funcs


def function_names(body):
    n, i = uleb(body, 0)
    i += n  # "name"
    names = {}
    while i < len(body):
        sub = body[i]
        size, i = uleb(body, i + 1)
        end = i + size
        if sub == 1:
            count, j = uleb(body, i)
            for _ in range(count):
                idx, j = uleb(body, j)
                n, j = uleb(body, j)
                names[idx] = body[j : j + n].decode("utf-8", "replace")
                j += n
        i = end
    return names


LEGACY = re.compile(r"^_?_ZN(.*)E$")
ESCAPES = {"$LT$": "<", "$GT$": ">", "$u20$": " ", "$RF$": "&", "$BP$": "*", "$C$": ",",
           "$u7b$": "{", "$u7d$": "}", "$u27$": "'", "$u5b$": "[", "$u5d$": "]", "$u3b$": ";",
           "$u7e$": "~", "$u21$": "!", "$u23$": "#", "$LP$": "(", "$RP$": ")", "$SP$": "@"}


def demangle(name):
    """Rust's legacy mangling, without the hash; other names as they are."""
    m = LEGACY.match(name)
    if not m:
        return name
    s, parts, i = m.group(1), [], 0
    while i < len(s) and s[i].isdigit():
        j = i
        while s[j].isdigit():
            j += 1
        n = int(s[i:j])
        parts.append(s[j : j + n])
        i = j + n
    if parts and re.fullmatch(r"h[0-9a-f]{16}", parts[-1]):
        parts.pop()
    out = []
    for p in parts:
        if p.startswith("_$"):
            p = p[1:]
        for k, v in ESCAPES.items():
            p = p.replace(k, v)
        out.append(p.replace("..", "::"))
    return "::".join(out)


def crate_of(name):
    n = name.lstrip("<&*").removeprefix("mut ").removeprefix("dyn ").lstrip("(<&*")
    # `<T as Trait>`, `<[T] as Trait>`, `<u8 as Trait>`: a type of no crate's path; the trait's.
    m = re.match(r"([^<>:]*?) as ([A-Za-z_][A-Za-z0-9_]*)::", n)
    if m and "::" not in m.group(1):
        return m.group(2)
    m = re.match(r"[A-Za-z_][A-Za-z0-9_]*", n)
    if not m:
        return "(other)"
    c = m.group(0)
    if c in ("impl", "i8", "i16", "i32", "i64", "u8", "u16", "u32", "u64", "f32", "f64",
             "usize", "isize", "bool", "char", "str"):
        return "core"
    if c in ("dlmalloc", "__rust_alloc", "__rdl_alloc", "memcpy", "memset", "memmove",
             "memcmp", "__multi3", "compiler_builtins"):
        return "compiler_builtins"
    if c.startswith("__wbg") or c.startswith("__wbindgen") or c.startswith("__externref"):
        return "wasm_bindgen"
    return c


def generic_free(name):
    """The name with its generic arguments dropped: bodies with the same one are copies. A `<`
    after a name (or `::`) opens generic arguments; one anywhere else opens a qualified path
    (`<A as B>::f`), whose trait is kept and whose type is a copy's argument."""
    out, stack = [], []
    for k, ch in enumerate(name):
        prev = name[k - 1] if k else " "
        if ch == "<":
            generic = prev.isalnum() or prev in "_:" or any(stack)
            stack.append(generic)
            if not generic:
                out.append(ch)
        elif ch == ">" and stack:
            if not stack.pop():
                out.append(ch)
        elif not any(stack):
            out.append(ch)
    text = "".join(out)
    # `<T as Trait>`: the type varies between copies, the trait does not.
    return re.sub(r"<[^<>]* as ", "<_ as ", text)


def weigh(path):
    b = open(path, "rb").read()
    names, bodies, imports, data = {}, [], 0, 0
    for sid, body in sections(b):
        if sid == 2:
            imports = imported_functions(body)
        elif sid == 10:
            count, i = uleb(body, 0)
            for _ in range(count):
                size, j = uleb(body, i)
                bodies.append(body[j : j + size])
                i = j + size
        elif sid == 11:
            data += len(body)
        elif sid == 0 and body[1 : 1 + body[0]] == b"name":
            names = function_names(body)
    if not names:
        raise SystemExit(f"weigh: {path} has no name section (weigh cargo's output)")
    crates = defaultdict(lambda: [0, 0, bytearray()])
    funcs = []
    copies = defaultdict(lambda: [0, 0])
    for k, body in enumerate(bodies):
        name = demangle(names.get(imports + k, f"func{imports + k}"))
        crate = crate_of(name)
        c = crates[crate]
        c[0] += len(body)
        c[1] += 1
        c[2] += body
        funcs.append((len(body), name))
        g = copies[generic_free(name)]
        g[0] += 1
        g[1] += len(body)
    code = sum(len(x) for x in bodies)
    rows = [(crate, c[0], c[1], len(zlib.compress(bytes(c[2]), 9))) for crate, c in crates.items()]
    rows.sort(key=lambda r: -r[1])
    funcs.sort(key=lambda f: -f[0])
    return {
        "file": path,
        "bytes": len(b),
        "code": code,
        "data": data,
        "crates": rows,
        "functions": funcs,
        "copies": sorted(((n, c, s) for n, (c, s) in copies.items() if c > 1), key=lambda r: -r[2]),
    }


def main():
    args = sys.argv[1:]
    if not args:
        raise SystemExit(__doc__)
    top = 20
    out = None
    if "--top" in args:
        k = args.index("--top")
        top = int(args[k + 1])
        del args[k : k + 2]
    if "--json" in args:
        k = args.index("--json")
        out = args[k + 1]
        del args[k : k + 2]
    w = weigh(args[0])
    print(f"weigh: {w['file']}: {w['bytes']:,} bytes: code {w['code']:,}, data {w['data']:,}")
    print(f"{'crate':<24} {'code':>10} {'share':>6} {'deflate':>9} {'functions':>9}")
    for crate, size, n, z in w["crates"][:top]:
        print(f"{crate:<24} {size:>10,} {100 * size / w['code']:>5.1f}% {z:>9,} {n:>9,}")
    rest = w["crates"][top:]
    if rest:
        print(f"{'(' + str(len(rest)) + ' more)':<24} {sum(r[1] for r in rest):>10,}")
    print(f"\nthe {top} largest functions:")
    for size, name in w["functions"][:top]:
        print(f"{size:>9,}  {name[:140]}")
    print(f"\nthe {top} generic functions with the most bytes in copies:")
    for name, count, size in w["copies"][:top]:
        print(f"{size:>9,}  {count:>4} copies  {name[:120]}")
    if out:
        with open(out, "w") as f:
            json.dump({k: v for k, v in w.items() if k != "functions"} | {"functions": w["functions"][:200]}, f, indent=1)


if __name__ == "__main__":
    main()
