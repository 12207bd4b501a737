// Finds the relative links of the project's Markdown pages that lead nowhere: a file or folder that
// does not exist, or a #fragment that names no heading of the Markdown page it points into (GitHub's
// heading anchors). Web links (http:, https:, mailto:) are not followed. Links inside code spans and
// fenced code blocks are text, not links, and are skipped.
//
// Usage: node tests/docs/doc_links.mjs [ROOT]   prints each broken link, exit 1 if there is one
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

// Folders that hold no page of ours: build trees, installed packages, run outputs, test fixtures.
const skippedDirs = [/^\.git$/, /^build/, /^node_modules$/, /^runs$/, /^fuzz-corpus$/, /^weights$/];
const skippedPaths = ['tests/data'];

export function markdownFiles(root) {
  const found = [];
  const walk = (dir) => {
    for (const entry of fs.readdirSync(dir, { withFileTypes: true })) {
      const full = path.join(dir, entry.name);
      const rel = path.relative(root, full).split(path.sep).join('/');
      if (entry.isDirectory()) {
        if (skippedDirs.some((re) => re.test(entry.name)) || skippedPaths.includes(rel)) continue;
        walk(full);
      } else if (entry.isFile() && entry.name.endsWith('.md')) {
        found.push(rel);
      }
    }
  };
  walk(root);
  return found.sort();
}

// The text with fenced code blocks and code spans blanked out (line numbers kept).
function withoutCode(text) {
  const lines = text.split('\n');
  let fence = null;
  const kept = lines.map((line) => {
    const opening = line.match(/^\s{0,3}(`{3,}|~{3,})/);
    if (fence) {
      if (opening && opening[1][0] === fence[0] && opening[1].length >= fence.length) fence = null;
      return '';
    }
    if (opening) {
      fence = opening[1];
      return '';
    }
    return line;
  });
  return kept.join('\n').replace(/(`+)[^`]*?\1/g, (m) => m.replace(/[^\n]/g, ' '));
}

// Every link target of a page: inline links and images, [text](target "title"), and reference
// definitions, [label]: target. Each with its line number.
export function linkTargets(text) {
  const plain = withoutCode(text);
  const targets = [];
  const lineOf = (index) => plain.slice(0, index).split('\n').length;
  const inline = /!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(\s*(<[^>]*>|[^\s()]*(?:\([^\s()]*\)[^\s()]*)*)(?:\s+(?:"[^"]*"|'[^']*'))?\s*\)/g;
  for (const m of plain.matchAll(inline)) targets.push({ target: m[1].replace(/^<|>$/g, ''), line: lineOf(m.index) });
  const reference = /^[ \t]{0,3}\[[^\]]+\]:\s*(\S+)/gm;
  for (const m of plain.matchAll(reference)) targets.push({ target: m[1].replace(/^<|>$/g, ''), line: lineOf(m.index) });
  return targets;
}

// GitHub's anchors of a page's headings: lower case, punctuation dropped, spaces to hyphens, and
// -1, -2, ... for a repeated heading.
export function headingAnchors(text) {
  const anchors = new Set();
  const seen = new Map();
  let fence = null;
  for (const line of text.split('\n')) {
    const opening = line.match(/^\s{0,3}(`{3,}|~{3,})/);
    if (fence) {
      if (opening && opening[1][0] === fence[0] && opening[1].length >= fence.length) fence = null;
      continue;
    }
    if (opening) {
      fence = opening[1];
      continue;
    }
    const heading = line.match(/^\s{0,3}#{1,6}\s+(.*?)\s*#*\s*$/);
    if (!heading) continue;
    const base = heading[1]
      .replace(/!?\[([^\]]*)\]\([^)]*\)/g, '$1')
      .toLowerCase()
      .replace(/[^\p{L}\p{N}\s_-]/gu, '')
      .replace(/\s/g, '-');
    const count = seen.get(base) ?? 0;
    seen.set(base, count + 1);
    anchors.add(count === 0 ? base : `${base}-${count}`);
  }
  return anchors;
}

const isWebLink = (target) => /^[a-z][a-z0-9+.-]*:/i.test(target);

// The broken links of the given pages (paths relative to root): [{file, line, target, why}].
export function brokenLinks(root, files = markdownFiles(root)) {
  const broken = [];
  const anchorsOf = new Map();
  const anchors = (file) => {
    if (!anchorsOf.has(file)) anchorsOf.set(file, headingAnchors(fs.readFileSync(file, 'utf8')));
    return anchorsOf.get(file);
  };
  for (const file of files) {
    const full = path.join(root, file);
    for (const { target, line } of linkTargets(fs.readFileSync(full, 'utf8'))) {
      if (target === '' || isWebLink(target)) continue;
      const hash = target.indexOf('#');
      const pathPart = decodeURIComponent(hash < 0 ? target : target.slice(0, hash));
      const fragment = hash < 0 ? null : decodeURIComponent(target.slice(hash + 1));
      const dest = pathPart === '' ? full : path.resolve(path.dirname(full), pathPart);
      if (!fs.existsSync(dest)) {
        broken.push({ file, line, target, why: 'no such file or folder' });
        continue;
      }
      if (fragment && dest.endsWith('.md') && fs.statSync(dest).isFile() && !anchors(dest).has(fragment)) {
        broken.push({ file, line, target, why: `no heading with the anchor #${fragment}` });
      }
    }
  }
  return broken;
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const root = path.resolve(process.argv[2] ?? path.join(path.dirname(fileURLToPath(import.meta.url)), '../..'));
  const broken = brokenLinks(root);
  for (const b of broken) console.log(`${b.file}:${b.line}: ${b.target}: ${b.why}`);
  console.log(`${markdownFiles(root).length} pages checked, ${broken.length} broken links`);
  process.exit(broken.length === 0 ? 0 : 1);
}
