#!/usr/bin/env python3
"""Checks that every #include in core/, render/, ui/ and app/ stays inside its layer.

The layers are read from CMakeLists.txt's manimo_library(NAME DIR DEPS ...) calls, so the
build and this check share one table. A file in DIR may include project headers from DIR and
from the folders of the libraries NAME links (transitively); never a "../" path; and, per
layer, no system header of a layer above it (core: no GL, GLFW or ImGui; render: no ImGui or
GLFW; ui: no GL or GLFW). The compiler already refuses most wrong project includes (each
library's include root holds only its own folder); this also catches system headers and
relative paths. Prints one line per violation; exits 1 if there is any.

--self-test: the tree must pass, and the same tree with a wrong include injected into each
layer must fail with the expected message.
"""
import os, re, sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FORBIDDEN = {  # top folder -> system header prefixes it may not include
    'core': ('GLFW/', 'glad/', 'GL/', 'imgui', 'backends/'),
    'render': ('imgui', 'backends/', 'GLFW/'),
    'ui': ('glad/', 'GL/', 'GLFW/', 'backends/'),
}
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.M)


def read_layers(cmake_text):
    libs = {}
    for m in re.finditer(r'manimo_library\((\w+)\s+([\w/]+)(?:\s+DEPS\s+([^)]*))?\)', cmake_text):
        deps = [d for d in (m.group(3) or '').split() if d.startswith('manimo_')]
        libs[m.group(1)] = (m.group(2), deps)
    return libs


def allowed_dirs(libs):
    def closure(name, seen):
        if name in seen or name not in libs:
            return seen
        seen.add(name)
        for d in libs[name][1]:
            closure(d, seen)
        return seen
    return {libs[n][0]: {libs[m][0] for m in closure(n, set())} for n in libs}


def owner_dir(path, dirs):
    """The library folder a file belongs to: the longest folder that is its direct parent."""
    parent = os.path.dirname(path)
    return parent if parent in dirs else None


def check(files, cmake_text):
    """files: {relative path: text}. Returns the violations, one line each."""
    libs = read_layers(cmake_text)
    allowed = allowed_dirs(libs)
    problems = []
    for path, text in sorted(files.items()):
        top = path.split('/')[0]
        lib_dir = owner_dir(path, allowed)
        for m in INCLUDE.finditer(text):
            kind, inc = m.group(1), m.group(2)
            line = text.count('\n', 0, m.start()) + 1
            where = f'{path}:{line}'
            if '..' in inc.split('/'):
                problems.append(f'{where}: relative include "{inc}": include from the repository root')
                continue
            bad = [p for p in FORBIDDEN.get(top, ()) if inc.startswith(p)]
            if bad:
                problems.append(f'{where}: {top}/ may not include <{inc}> (a layer above it)')
                continue
            if kind == '"' and lib_dir and inc.split('/')[0] in ('core', 'render', 'ui', 'app'):
                target = os.path.dirname(inc)
                if target not in allowed[lib_dir]:
                    problems.append(f'{where}: {lib_dir} may not include "{inc}" '
                                    f'({target} is not a library it links; see CMakeLists.txt)')
    return problems


def tree_files():
    files = {}
    for top in ('core', 'render', 'ui', 'app'):
        for dirpath, _, names in os.walk(os.path.join(ROOT, top)):
            for n in names:
                if n.endswith(('.h', '.cpp')):
                    full = os.path.join(dirpath, n)
                    with open(full, encoding='utf-8', errors='replace') as f:
                        files[os.path.relpath(full, ROOT)] = f.read()
    return files


def main():
    with open(os.path.join(ROOT, 'CMakeLists.txt')) as f:
        cmake_text = f.read()
    files = tree_files()
    problems = check(files, cmake_text)
    for p in problems:
        print(p)
    if problems:
        return 1
    if '--self-test' in sys.argv:
        injections = {  # file to break -> (include line, expected words)
            'core/space/space.h': ('#include <imgui.h>', 'core/ may not include <imgui.h>'),
            'core/motion/motion.h': ('#include <GLFW/glfw3.h>', 'may not include <GLFW/glfw3.h>'),
            'render/camera.h': ('#include "ui/model/playback.h"', 'render may not include "ui/model/playback.h"'),
            'core/space/synthesis.h': ('#include "core/demo/demo_walk.h"', 'core/space may not include'),
            'ui/model/playback.h': ('#include "../../core/base/result.h"', 'relative include'),
            'ui/actions/editor_state.h': ('#include <glad/gl.h>', 'ui/ may not include <glad/gl.h>'),
        }
        for path, (line, expected) in injections.items():
            broken = dict(files)
            broken[path] = line + '\n' + files[path]
            found = check(broken, cmake_text)
            if not any(expected in p and p.startswith(path + ':1:') for p in found):
                print(f'self-test: injecting {line!r} into {path} was not caught: {found}')
                return 1
        print(f'layers ok: {len(files)} files; {len(injections)} injected violations caught')
    return 0


if __name__ == '__main__':
    sys.exit(main())
