// The Foxglove schemas a recording stores (compiled from the project's schemas/proto/foxglove)
// against Foxglove's own published ones (@foxglove/schemas' .proto files): every message type the
// schema reaches, field by field (name, number, type, repeated) and every enum value, so that
// Foxglove reads the recording as it reads its own messages.
import assert from "node:assert/strict";
import { existsSync } from "node:fs";
import path from "node:path";
import { requireWeb, sourceDir } from "./web_modules.mjs";

const protobuf = requireWeb("protobufjs");
const descriptor = requireWeb("protobufjs/ext/descriptor");
const foxgloveProtoDir = path.join(sourceDir, "web/node_modules/@foxglove/schemas/schemas/proto");
if (!existsSync(path.join(foxgloveProtoDir, "foxglove"))) {
  console.log(`SKIP: @foxglove/schemas is not installed in web/node_modules (run scripts/setup.sh)`);
  process.exit(77);
}

function published(name) {
  const root = new protobuf.Root();
  root.resolvePath = (origin, target) => (target.startsWith("google/") ? target : path.join(foxgloveProtoDir, target));
  root.loadSync(`foxglove/${name.replace(/^foxglove\./, "")}.proto`, { keepCase: true });
  root.resolveAll();
  return root.lookupType(name);
}

function shape(type, seen = new Map()) {
  if (seen.has(type.fullName)) return seen;
  const fields = type.fieldsArray
    .map((f) => ({ name: f.name, id: f.id, type: f.resolvedType ? f.resolvedType.fullName : f.type, repeated: f.repeated }))
    .sort((a, b) => a.id - b.id);
  seen.set(type.fullName, fields);
  for (const f of type.fieldsArray) {
    if (f.resolvedType instanceof protobuf.Type) shape(f.resolvedType, seen);
    if (f.resolvedType instanceof protobuf.Enum) seen.set(f.resolvedType.fullName, Object.entries(f.resolvedType.values).sort());
  }
  return seen;
}

// A schema record of a recording (@mcap/core's): a FileDescriptorSet whose type is Foxglove's.
// Returns the number of message and enum types compared.
export function assertPublishedFoxgloveSchema(schema) {
  assert.equal(schema.encoding, "protobuf");
  const stored = protobuf.Root.fromDescriptor(descriptor.FileDescriptorSet.decode(schema.data)).lookupType(schema.name);
  stored.root.resolveAll();
  const ours = shape(stored);
  const theirs = shape(published(schema.name));
  assert.deepEqual([...ours.keys()].sort(), [...theirs.keys()].sort(), `${schema.name}: the types it reaches`);
  for (const [name, fields] of theirs) assert.deepEqual(ours.get(name), fields, `${schema.name}: ${name}`);
  return theirs.size;
}
