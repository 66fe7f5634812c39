#!/usr/bin/env python3
"""Lists the functions of C++ sources longer than a limit (lines from the signature's first line to the closing
brace). A brace-matching scan, not a parser: comments, strings and character literals are skipped, namespace and
class bodies are entered, and everything else at that depth that opens a brace is taken as a function body.
Usage: function-lengths.py [--max N] FILE...   (exit 1 when a function is longer than N)."""
import re
import sys


def strip(text):
    """Blanks out comments, string and character literals, keeping line breaks."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith('//', i):
            j = text.find('\n', i)
            j = n if j < 0 else j
            i = j
        elif text.startswith('/*', i):
            j = text.find('*/', i + 2)
            j = n if j < 0 else j + 2
            out.append('\n' * text.count('\n', i, j))
            i = j
        elif c == 'R' and text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(')' + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append('""' + '\n' * text.count('\n', i, j))
            i = j
        elif c in '"\'':
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == '\\' else 1
            out.append(c + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return ''.join(out)


def functions(path):
    text = strip(open(path, encoding='utf-8').read())
    lines = text.split('\n')
    stack = []  # per open brace: ('scope' | 'body', start line, name)
    header_start = None
    for ln, line in enumerate(lines, 1):
        in_body = any(kind == 'body' for kind, _, _ in stack)
        if not in_body and header_start is None and line.strip() and not line.strip().startswith('#'):
            header_start = ln
        for ch in line:
            if ch == '{':
                if in_body:
                    stack.append(('block', ln, ''))
                    continue
                head = ' '.join(lines[(header_start or ln) - 1:ln])
                head = head[:head.rfind('{')] if '{' in head else head
                if re.search(r'\b(namespace|class|struct|union|enum)\b[^()]*$', head) or re.search(r'=\s*$', head):
                    stack.append(('scope', ln, ''))
                else:
                    name = re.findall(r'([~\w:]+(?:operator\S*)?)\s*\(', head)
                    stack.append(('body', header_start or ln, name[0] if name else '?'))
                    in_body = True
                header_start = None
            elif ch == '}':
                if not stack:
                    continue
                kind, start, name = stack.pop()
                if kind == 'body':
                    yield name, start, ln
                in_body = any(k == 'body' for k, _, _ in stack)
                if not in_body:
                    header_start = None
            elif ch == ';' and not in_body:
                header_start = None


def main(argv):
    limit, files = 150, []
    it = iter(argv)
    for a in it:
        if a == '--max':
            limit = int(next(it))
        else:
            files.append(a)
    bad = 0
    for f in files:
        for name, start, end in functions(f):
            length = end - start + 1
            if length > limit:
                print(f'{f}:{start}: {name} is {length} lines (limit {limit})')
                bad += 1
    return 1 if bad else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
