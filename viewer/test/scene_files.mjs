// The page's scene-file reader (src/scene.js, src/moveit.js) outside the browser:
//   node viewer/test/scene_files.mjs < {"baseFrames": [...], "files": [{"name": ..., "text": ...}]}
// prints, per file, {"obstacles": [...]} (the wire obstacles the page would send) or {"error": detail}.
// tests/unit/viewer/test_scene_files.py compares them with the Python reader's.
import { readFileSync } from 'node:fs';
import { parseSceneText } from '../src/scene.js';

const { baseFrames = [], files } = JSON.parse(readFileSync(0, 'utf8'));
const results = files.map(({ name, text }) => {
  try {
    return { obstacles: parseSceneText(text, name, baseFrames) };
  } catch (err) {
    if (!err.problem) throw err; // not a scene file's fault: a bug of the reader
    return { error: err.problem.detail };
  }
});
process.stdout.write(JSON.stringify(results));
