#!/usr/bin/env python3
"""Bytes of a wasm module by crate, from its name section.

    scripts/wasm-sizes.py MODULE.wasm [--top N] [--fn CRATE]

MODULE must still have its name section (wasm-bindgen without --remove-name-section). Each
function body is charged to the crate its (demangled) name starts with; generic functions are
charged to the crate of the impl or trait named first, e.g. `<egui::Ui as ...>` to egui, and
`core::ptr::drop_in_place<wgpu_core::...>` to wgpu_core rather than core. Prints, per crate:
the raw bytes of its code bodies, and those bodies gzip -9'd together (the crate's code alone:
gzip across the whole module compresses somewhat better, so the gzip column sums to a bit more
than the module's real gzip). Data segments and the other sections are listed by themselves.
"""
import gzip, re, sys, zlib
from collections import defaultdict

def leb(b, i):
    r = s = 0
    while True:
        x = b[i]; i += 1
        r |= (x & 0x7f) << s; s += 7
        if x < 0x80: return r, i

def sections(b):
    assert b[:4] == b'\0asm'
    i = 8
    while i < len(b):
        sid = b[i]; size, j = leb(b, i + 1)
        yield sid, j, j + size, i
        i = j + size

GENERIC_WRAPPERS = ('core::', 'alloc::', 'std::')

def demangle_legacy(n):
    # _ZN...E legacy Rust mangling, which lld leaves alone in some names
    if not n.startswith('_ZN'): return n
    i, parts = 3, []
    while i < len(n) and n[i].isdigit():
        j = i
        while n[j].isdigit(): j += 1
        l = int(n[i:j]); parts.append(n[j:j + l]); i = j + l
    if parts and re.fullmatch(r'h[0-9a-f]{16}', parts[-1]): parts.pop()
    s = '::'.join(parts)
    for a, c in (('$LT$', '<'), ('$GT$', '>'), ('$u20$', ' '), ('$C$', ','), ('$RF$', '&'), ('..', '::'), ('$BP$', '*'), ('$u7b$', '{'), ('$u7d$', '}')):
        s = s.replace(a, c)
    return s

STD = ('core', 'alloc', 'std')

def crate_of(name):
    name = demangle_legacy(name)
    # the crate names: path starts (at the beginning, or after '<', ',', '&', '(', '*', ' ')
    crates = [c for c in re.findall(r'(?:^|[<,&( *])([A-Za-z_][A-Za-z0-9_]*)(?:\[[0-9a-f]+\])?::', name)]
    if not crates:
        return '(unnamed: wasm-bindgen and linker glue)' if not name or name.startswith('__') or ' shim' in name else '(no path: ' + name.split('.')[0][:30] + ')'
    if crates[0] in STD:
        # generic std code (drop_in_place<T>, Vec<T>::push, <&T as Debug>::fmt ...) goes to the
        # first non-std crate among its type arguments, else to std itself
        for c in crates[1:]:
            if c not in STD and c not in ('T', 'A', 'I', 'R', 'F', 'K', 'V', 'S'):
                return c
        return 'std (core, alloc, std)'
    return crates[0]

def main():
    path = sys.argv[1]
    top = int(sys.argv[sys.argv.index('--top') + 1]) if '--top' in sys.argv else 40
    show_fn = sys.argv[sys.argv.index('--fn') + 1] if '--fn' in sys.argv else None
    b = open(path, 'rb').read()
    n_imported = 0; code = None; datas = []; other = defaultdict(int); names = {}
    for sid, s, e, hdr in sections(b):
        if sid == 2:
            cnt, i = leb(b, s)
            for _ in range(cnt):
                l, i = leb(b, i); i += l
                l, i = leb(b, i); i += l
                kind = b[i]; i += 1
                if kind == 0: _, i = leb(b, i); n_imported += 1
                elif kind == 1: i += 1; f, i = leb(b, i); _, i = leb(b, i); i = leb(b, i)[1] if f & 1 else i
                elif kind == 2: f, i = leb(b, i); _, i = leb(b, i); i = leb(b, i)[1] if f & 1 else i
                elif kind == 3: i += 2
            other['imports'] += e - hdr
        elif sid == 10:
            code = (s, e)
        elif sid == 11:
            cnt, i = leb(b, s)
            for _ in range(cnt):
                flag, i = leb(b, i)
                if flag == 2: _, i = leb(b, i)
                if flag in (0, 2):
                    while b[i] != 0x0b: i += 1
                    i += 1
                l, i = leb(b, i); datas.append(b[i:i + l]); i += l
        elif sid == 0:
            l, i = leb(b, s); nm = b[i:i + l].decode(); i += l
            if nm == 'name':
                while i < e:
                    sub = b[i]; size, j = leb(b, i + 1)
                    if sub == 1:
                        cnt, k = leb(b, j)
                        for _ in range(cnt):
                            idx, k = leb(b, k); l, k = leb(b, k)
                            names[idx] = b[k:k + l].decode('utf-8', 'replace'); k += l
                    i = j + size
                other['custom: name (not shipped)'] += e - hdr
            else:
                other['custom: ' + nm] += e - hdr
        else:
            other[{1: 'types', 3: 'function decls', 4: 'table', 5: 'memory', 6: 'globals', 7: 'exports', 8: 'start', 9: 'elements', 12: 'datacount'}.get(sid, str(sid))] += e - hdr
    bodies = defaultdict(list); fns = defaultdict(list)
    s, e = code
    cnt, i = leb(b, s)
    for k in range(cnt):
        size, j = leb(b, i)
        body = b[i:j + size]
        nm = names.get(n_imported + k, '')
        c = crate_of(nm)
        bodies[c].append(body); fns[c].append((len(body), demangle_legacy(nm)))
        i = j + size
    total = len(b); gz_total = len(gzip.compress(b, 9))
    code_total = sum(len(x) for v in bodies.values() for x in v)
    data = b''.join(datas)
    print(f'module {path}: {total} bytes, {gz_total} by gzip -9')
    print(f'code section: {code_total} bytes in {cnt} functions; data segments: {len(data)} bytes, {len(gzip.compress(data, 9))} by gzip -9')
    rows = []
    for c, v in bodies.items():
        raw = sum(len(x) for x in v)
        rows.append((raw, len(zlib.compress(b''.join(v), 9)), len(v), c))
    rows.sort(reverse=True)
    print(f'\n| crate | functions | code bytes | share of code | gzip -9 of its code |')
    print('|---|---:|---:|---:|---:|')
    rest = [0, 0, 0]
    for n, (raw, gz, nf, c) in enumerate(rows):
        if n < top:
            print(f'| `{c}` | {nf} | {raw} | {100 * raw / code_total:.1f} % | {gz} |')
        else:
            rest[0] += raw; rest[1] += gz; rest[2] += nf
    if rest[0]:
        print(f'| {len(rows) - top} other crates | {rest[2]} | {rest[0]} | {100 * rest[0] / code_total:.1f} % | {rest[1]} |')
    print(f'| **all code** | {cnt} | {code_total} | 100 % | {len(zlib.compress(b[s:e], 9))} (whole section) |')
    print('\nother sections:')
    for k, v in sorted(other.items(), key=lambda x: -x[1]):
        print(f'  {k}: {v}')
    if show_fn:
        print(f'\nlargest functions of {show_fn}:')
        for sz, nm in sorted(fns[show_fn], reverse=True)[:40]:
            print(f'  {sz:8d}  {nm[:200]}')

main()
