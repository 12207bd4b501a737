// Every relative link of README.md, docs/*.md and the other Markdown pages of the project leads to a
// file or folder that exists, and every #fragment to a heading of the page it points into.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { brokenLinks, markdownFiles, linkTargets, headingAnchors } from './doc_links.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');

test('every relative link of the project pages resolves', () => {
  const files = markdownFiles(root);
  for (const page of ['README.md', 'docs/method.md', 'src/server/README.md']) assert.ok(files.includes(page), page);
  const broken = brokenLinks(root, files).map((b) => `${b.file}:${b.line}: ${b.target}: ${b.why}`);
  assert.deepEqual(broken, []);
});

test('a missing file, a missing heading and a link in code are told apart', () => {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'doc-links-'));
  try {
    fs.mkdirSync(path.join(dir, 'docs'));
    fs.writeFileSync(path.join(dir, 'docs', 'speed.md'), '# Speed\n\n## How to measure: `bench/`\n\n## Speed\n');
    fs.writeFileSync(path.join(dir, 'README.md'), [
      '# A page',
      '[ok](docs/speed.md) [ok anchor](docs/speed.md#how-to-measure-bench) [second](docs/speed.md#speed-1)',
      '![picture](docs/gone.png) and [a folder](docs/) and [web](https://example.org/x.md)',
      '[bad anchor](docs/speed.md#how-to-measure) [own](#a-page) [own bad](#nowhere)',
      '`[in code](docs/nothing.md)`',
      '```', '[in a fence](docs/nothing.md)', '```',
      '[ref]: docs/missing.md',
    ].join('\n'));
    const broken = brokenLinks(dir, markdownFiles(dir)).map((b) => `${b.line} ${b.target}`);
    assert.deepEqual(broken.sort(), ['3 docs/gone.png', '4 #nowhere', '4 docs/speed.md#how-to-measure', '9 docs/missing.md']);
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
});

test('link targets and anchors are read as GitHub reads them', () => {
  assert.deepEqual(linkTargets('[a](x.md "title") [b [c]](<y z.md>)').map((t) => t.target), ['x.md', 'y z.md']);
  const anchors = headingAnchors('## Many machines: evaluation games on a cluster\n## What `table1.md` holds\n## Ünïcode 1.5 x\n');
  assert.ok(anchors.has('many-machines-evaluation-games-on-a-cluster'));
  assert.ok(anchors.has('what-table1md-holds'));
  assert.ok(anchors.has('ünïcode-15-x'));
});
