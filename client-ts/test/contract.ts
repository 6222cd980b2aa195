/**
 * Checks every real answer against openapi.yaml: an openapi-fetch middleware that validates the body
 * of each response with Ajv (JSON Schema 2020-12, the dialect of OpenAPI 3.1) against the schema the
 * document declares for its operation, status and media type, and records which operations answered.
 */
import { readFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

import { Ajv2020, type ValidateFunction } from "ajv/dist/2020.js";
import type { Middleware } from "openapi-fetch";
import { parse } from "yaml";

const HERE = dirname(fileURLToPath(import.meta.url));
/** The repository root: this file runs from client-ts/dist/test/ (compiled) or client-ts/test/. */
const ROOT = [join(HERE, "..", ".."), join(HERE, "..", "..", "..")].find((d) => {
  try {
    readFileSync(join(d, "openapi.yaml"));
    return true;
  } catch {
    return false;
  }
});
if (ROOT === undefined) throw new Error(`openapi.yaml not found above ${HERE}`);

interface MediaType {
  schema?: unknown;
}
interface Operation {
  operationId: string;
  responses: Record<string, { content?: Record<string, MediaType> }>;
}
type Document = { paths: Record<string, Record<string, Operation>>; components: unknown };

export const DOCUMENT = parse(readFileSync(join(ROOT, "openapi.yaml"), "utf8")) as Document;

// strict: false: the document carries keywords Ajv does not know (discriminator, x-gmmgrasp-limit).
const ajv = new Ajv2020({ strict: false, allErrors: true, validateFormats: false });
ajv.addSchema({ $id: "openapi.yaml", components: DOCUMENT.components });
const compiled = new Map<string, ValidateFunction>();

function validatorFor(schema: unknown): ValidateFunction {
  const key = JSON.stringify(schema);
  let validate = compiled.get(key);
  if (validate === undefined) {
    // refs in the document are "#/components/...": resolve them against the document's $id
    const rebased = JSON.parse(key.replaceAll('"$ref":"#/', '"$ref":"openapi.yaml#/'));
    validate = ajv.compile(rebased as object);
    compiled.set(key, validate);
  }
  return validate;
}

export interface Seen {
  operationId: string;
  status: number;
}

/** Every answer checked so far, in order. */
export const seen: Seen[] = [];

/** The middleware: throws (failing the calling test) when an answer is not what the document says. */
export const validateAnswers: Middleware = {
  async onResponse({ request, response, schemaPath }) {
    const method = request.method.toLowerCase();
    const op = DOCUMENT.paths[schemaPath]?.[method];
    if (op === undefined) throw new Error(`${method} ${schemaPath}: not an operation of openapi.yaml`);
    const status = String(response.status);
    const declared = op.responses[status] ?? op.responses[`${status[0]}XX`] ?? op.responses.default;
    if (declared === undefined) {
      throw new Error(`${op.operationId}: status ${status} is not declared (${Object.keys(op.responses)})`);
    }
    const media = (response.headers.get("content-type") ?? "").split(";")[0]!.trim();
    const content = declared.content ?? {};
    if (!(media in content)) {
      throw new Error(`${op.operationId} ${status}: content type ${media} not declared (${Object.keys(content)})`);
    }
    if (media.endsWith("json")) {
      const body: unknown = await response.clone().json();
      const validate = validatorFor(content[media]!.schema);
      if (!validate(body)) {
        const text = JSON.stringify(body).slice(0, 400);
        throw new Error(`${op.operationId} ${status}: ${ajv.errorsText(validate.errors)}\n${text}`);
      }
    }
    seen.push({ operationId: op.operationId, status: response.status });
    return response;
  },
};

/** The operationIds of openapi.yaml. */
export function allOperations(): string[] {
  return Object.values(DOCUMENT.paths).flatMap((item) => Object.values(item).map((op) => op.operationId));
}
