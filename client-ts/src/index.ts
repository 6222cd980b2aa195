/**
 * TypeScript client for the gmmgrasp HTTP API.
 *
 * The types (`schema.d.ts`) are generated from `openapi.yaml` by openapi-typescript
 * (`npm run generate`, with `--default-non-nullable false` so that a property with a server-side
 * default stays optional); the calls go through openapi-fetch, which checks paths, bodies and
 * answers against those types. Every error answer is an RFC 9457 problem (`Problem`).
 */
import createClient, { type Client, type ClientOptions } from "openapi-fetch";

import type { components, operations, paths } from "./schema.js";

export type { components, operations, paths } from "./schema.js";

/** Every named wire schema: `Schemas["PlanRequest"]`, `Schemas["Pose"]`, ... */
export type Schemas = components["schemas"];
/** RFC 9457 problem details, the body of every 4xx/5xx answer. */
export type Problem = Schemas["Problem"];
export type Pose = Schemas["Pose"];
export type Quaternion = Schemas["Quaternion"];

/** The client: `client.POST("/v1/robots/{robot}/plan", { params: { path: { robot } }, body })`. */
export type GmmgraspClient = Client<paths>;

export interface GmmgraspClientOptions extends Omit<ClientOptions, "baseUrl"> {
  /** An API key (`gmmgrasp keys create`); sent as `Authorization: Bearer <key>`. */
  apiKey?: string;
}

/** A client for the service at `baseUrl` (e.g. `http://127.0.0.1:8000`). */
export function createGmmgraspClient(baseUrl: string, options: GmmgraspClientOptions = {}): GmmgraspClient {
  const { apiKey, headers, ...rest } = options;
  const auth: Record<string, string> = apiKey ? { Authorization: `Bearer ${apiKey}` } : {};
  return createClient<paths>({
    baseUrl: baseUrl.replace(/\/+$/, ""),
    headers: { ...auth, ...(headers as Record<string, string> | undefined) },
    ...rest,
  });
}

/** `true` when `value` is a problem body (an error answer, whatever its status). */
export function isProblem(value: unknown): value is Problem {
  if (typeof value !== "object" || value === null) return false;
  const p = value as Record<string, unknown>;
  return typeof p.type === "string" && typeof p.status === "number" && typeof p.code === "string";
}

/** The quaternion (x, y, z, w) of no rotation. */
export const IDENTITY: Quaternion = { x: 0, y: 0, z: 0, w: 1 };

/** A wire pose from a position in [m] and an orientation (x, y, z, w). */
export function makePose(x: number, y: number, z: number, orientation: Quaternion = IDENTITY): Pose {
  return { position: { x, y, z }, orientation: { ...orientation } };
}
