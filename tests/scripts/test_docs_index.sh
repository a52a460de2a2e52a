#!/usr/bin/env bash
# The documentation holds together: README.md links docs/README.md (the index), the index
# links every page of docs/ (a new page must be added to it) and results/README.md, every
# relative link and image of README.md, docs/**/*.md and results/**/README.md points to a
# file that exists, and every chart of the speed-accuracy sweep
# (docs/figures/speed_accuracy_*.png) is shown in docs/speed_accuracy.md (the text named
# them as paths and showed none). Data live in results/, not docs/: docs/ holds no CSV
# but the mean curves fdem_study_report plots (docs/figures/ensemble/), and every folder
# of results/ that is not a case (no case.json) has a README.md saying what made it.
# Environment: FDEM_SOURCE_DIR.
set -euo pipefail
cd "$FDEM_SOURCE_DIR"
python3 - <<'PY'
import glob, os, re, sys
bad = []
def links(path):
    text = open(path, encoding='utf-8').read()
    text = re.sub(r'```.*?```', '', text, flags=re.S)   # code blocks
    text = re.sub(r'`[^`\n]*`', '', text)               # inline code
    return [m.group(1) for m in re.finditer(r'!?\[[^\]]*\]\(([^)\s]+)\)', text)]
def local(target):
    return not (re.match(r'[a-z]+:', target) or target.startswith('#'))
pages = (['README.md'] + sorted(glob.glob('docs/*.md')) + sorted(glob.glob('docs/*/*.md')) +
         sorted(glob.glob('results/**/README.md', recursive=True)))
for page in pages:
    for t in links(page):
        if local(t) and not os.path.exists(os.path.normpath(os.path.join(os.path.dirname(page), t.split('#')[0]))):
            bad.append(f'{page}: broken link {t}')
if 'docs/README.md' not in [os.path.normpath(t) for t in links('README.md')]:
    bad.append('README.md does not link docs/README.md')
if not os.path.exists('docs/README.md'):
    print('no docs/README.md (the index)')
    sys.exit(1)
indexed = {os.path.normpath(os.path.join('docs', t.split('#')[0])) for t in links('docs/README.md') if local(t)}
for page in sorted(glob.glob('docs/*.md')) + ['results/README.md']:
    if page != 'docs/README.md' and page not in indexed:
        bad.append(f'docs/README.md does not link {page}')
for csv in sorted(glob.glob('docs/**/*.csv', recursive=True)):
    if not csv.startswith('docs/figures/ensemble/'):
        bad.append(f'{csv}: data belong in results/, not docs/')
for d, subdirs, files in os.walk('results'):
    if 'case.json' not in files and 'README.md' not in files:
        bad.append(f'{d}/ has no README.md (which command and commit made its data)')
shown = {os.path.normpath(os.path.join('docs', m.group(1)))
         for m in re.finditer(r'!\[[^\]]*\]\(([^)\s]+)\)', open('docs/speed_accuracy.md', encoding='utf-8').read())}
for png in sorted(glob.glob('docs/figures/speed_accuracy_*.png')):
    if png not in shown:
        bad.append(f'docs/speed_accuracy.md does not show {png}')
print('\n'.join(bad) if bad else 'test_docs_index: ok')
sys.exit(1 if bad else 0)
PY
