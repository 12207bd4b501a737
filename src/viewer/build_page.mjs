// Writes one self-contained HTML replay of a game: the page, its script (the modules of this folder
// joined into one, since a page opened from file:// may not load modules) and the gzipped log as
// base64, plus the decision logs when given. Used by scripts/view.sh and the tests.
//   node src/viewer/build_page.mjs GAME.rcg[.gz] [--decisions DIR] [--out FILE.html] [--side UNUM=l|r ...]
// Exit status: 0 written; 2 bad input (a log that is not a text .rcg v4-v6: nothing written; a
// damaged or cut log: the page is written with what could be read, and the message says where it
// stopped); 1 for anything else (cannot write the file).

import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';
import { readRcgBytes } from './reader.js';

const here = path.dirname(fileURLToPath(import.meta.url));

// The page's modules, each after the ones it imports.
export const MODULES = ['model', 'reader', 'view', 'decisions', 'renderer', 'overlay', 'timeline', 'controls', 'loader', 'main'];

// Turns one ES module into a function body: its imports become reads of the modules before it,
// its exports the object it returns. Only the forms this folder uses are accepted, so a new form
// is an error here rather than a broken page.
export function wrapModule(name, source) {
  const exported = [];
  let body = source.replace(/^import \{([^}]*)\} from '\.\/([a-z_]+)\.js';$/gm, (_, names, from) => {
    const bindings = names.split(',').map((n) => n.trim()).filter(Boolean).map((n) => n.replace(/\s+as\s+/, ': '));
    return `const { ${bindings.join(', ')} } = modules['${from}'];`;
  });
  body = body.replace(/^export (async function|function|class|const|let) ([A-Za-z_$][\w$]*)/gm, (_, kind, id) => {
    exported.push(id);
    return `${kind} ${id}`;
  });
  if (/^\s*(import|export)\b/m.test(body)) throw new Error(`${name}.js: an import or export form the bundler does not know`);
  return `modules['${name}'] = (() => {\n${body}\nreturn { ${exported.join(', ')} };\n})();\n`;
}

export function bundleScript() {
  const parts = MODULES.map((name) => wrapModule(name, fs.readFileSync(path.join(here, `${name}.js`), 'utf8')));
  return `(() => {\n'use strict';\nconst modules = {};\n${parts.join('\n')}})();\n`;
}

// The decision logs of one game folder's decisions/ (mf_N.csv, options/mf_N.csv, episodes/mf_N.csv).
export function readDecisionDir(dir) {
  if (!fs.existsSync(dir) || !fs.statSync(dir).isDirectory()) throw new Error(`${dir}: no such folder`);
  const files = { decisions: {}, options: {}, episodes: {} };
  const csvs = (sub) => {
    const d = path.join(dir, sub);
    return fs.existsSync(d) ? fs.readdirSync(d).filter((n) => /^mf_\d+\.csv$/.test(n)).sort() : [];
  };
  for (const n of csvs('')) files.decisions[n] = fs.readFileSync(path.join(dir, n), 'utf8');
  for (const n of csvs('options')) files.options[n] = fs.readFileSync(path.join(dir, 'options', n), 'utf8');
  for (const n of csvs('episodes')) files.episodes[n] = fs.readFileSync(path.join(dir, 'episodes', n), 'utf8');
  if (Object.keys(files.decisions).length === 0) throw new Error(`${dir}: no decision log (mf_<unum>.csv) in it`);
  return files;
}

// The log's bytes, and a note when the gzip data ends early (what came before is still returned).
export function logBytes(bytes) {
  if (!(bytes[0] === 0x1f && bytes[1] === 0x8b)) return { data: bytes, endedEarly: null };
  try {
    return { data: zlib.gunzipSync(bytes), endedEarly: null };
  } catch (error) {
    let partial = Buffer.alloc(0);
    try {
      partial = zlib.gunzipSync(bytes, { finishFlush: zlib.constants.Z_SYNC_FLUSH });
    } catch {
      // damaged inside, not only cut short: nothing can be read
    }
    return { data: partial, endedEarly: `the compressed data is cut short or damaged (${error.message})` };
  }
}

// The base64 in pieces of 64 kB, each its own inert script element: Chromium parses many short text
// nodes about twice as fast as one of several megabytes.
function dataScripts(base64) {
  const pieces = [];
  for (let at = 0; at < base64.length; at += 1 << 16) {
    pieces.push(`<script type="application/octet-stream" class="rcg-data">${base64.slice(at, at + (1 << 16))}</script>`);
  }
  return pieces.join('\n');
}

const scriptSafe = (text) => text.replace(/<\/(script)/gi, '<\\/$1').replace(/<!--/g, '<\\!--');

export function buildPage({ rcgBytes, title, decisionFiles = null, sides = {} }) {
  const gz = rcgBytes[0] === 0x1f && rcgBytes[1] === 0x8b ? rcgBytes : zlib.gzipSync(rcgBytes, { level: 6 });
  const template = fs.readFileSync(path.join(here, 'page.html'), 'utf8');
  const decisions = decisionFiles ? JSON.stringify({ ...decisionFiles, sides }) : '';
  const values = {
    TITLE: title.replace(/[<>&]/g, '_'),
    STYLE: fs.readFileSync(path.join(here, 'page.css'), 'utf8'),
    RCG_DATA: dataScripts(Buffer.from(gz).toString('base64')),
    DECISIONS_JSON: scriptSafe(decisions),
    SCRIPT: scriptSafe(bundleScript()),
  };
  return template.replace(/\{\{([A-Z_0-9]+)\}\}/g, (_, key) => values[key]);
}

function defaultOut(game) {
  return game.replace(/\.rcg(\.gz)?$/, '') + '.html';
}

function usage(message) {
  process.stderr.write(`view: ${message}\nusage: scripts/view.sh GAME.rcg[.gz] [--decisions DIR] [--out FILE.html] [--side UNUM=l|r]\n`);
  process.exit(2);
}

export function main(argv) {
  let game = null;
  let decisionsDir = null;
  let out = null;
  const sides = {};
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a === '--decisions') decisionsDir = argv[++i];
    else if (a === '--out') out = argv[++i];
    else if (a === '--side') {
      const m = /^(\d+)=([lr])$/.exec(argv[++i] ?? '');
      if (!m) usage('--side wants UNUM=l or UNUM=r');
      sides[m[1]] = m[2];
    } else if (a === '-h' || a === '--help') {
      process.stdout.write('usage: scripts/view.sh GAME.rcg[.gz] [--decisions DIR] [--out FILE.html] [--side UNUM=l|r]\n' +
        'writes one self-contained HTML replay of a game log and prints its path (see src/viewer/README.md)\n');
      process.exit(0);
    }
    else if (a.startsWith('-')) usage(`unknown option '${a}'`);
    else if (game === null) game = a;
    else usage(`one game log only ('${a}' is a second one)`);
    if ((a === '--decisions' || a === '--out') && argv[i] === undefined) usage(`${a} needs a value`);
  }
  if (game === null) usage('no game log given');
  if (!fs.existsSync(game)) usage(`${game}: no such file`);
  const bytes = fs.readFileSync(game);
  const { data, endedEarly } = logBytes(bytes);
  const read = readRcgBytes(new Uint8Array(data.buffer, data.byteOffset, data.length), endedEarly);
  if (read.error) {
    process.stderr.write(`view: ${game}: ${read.error}; no page written\n`);
    process.exit(2);
  }
  let decisionFiles = null;
  if (decisionsDir !== null) {
    try {
      decisionFiles = readDecisionDir(decisionsDir);
    } catch (error) {
      process.stderr.write(`view: ${error.message}\n`);
      process.exit(2);
    }
  }
  const target = out ?? defaultOut(game);
  const html = buildPage({ rcgBytes: bytes, title: path.basename(game), decisionFiles, sides });
  const temporary = `${target}.tmp${process.pid}`;
  fs.writeFileSync(temporary, html);
  fs.renameSync(temporary, target);
  process.stdout.write(`${path.resolve(target)}\n`);
  if (read.warning) {
    process.stderr.write(`view: ${game}: ${read.warning}\n`);
    process.exit(2);
  }
  return 0;
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) main(process.argv.slice(2));
