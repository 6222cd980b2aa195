/**
 * The TypeScript client against a live service (GMMGRASP_URL; tests/integration/test_ts_client.py
 * starts one on a free loopback port and runs `npm test`). Every operation is called, every answer is
 * checked against openapi.yaml (test/contract.ts), and the last test fails if an operation of the
 * document was never answered with a 2xx (a new operation needs a call here).
 */
import assert from "node:assert/strict";
import { after, describe, test } from "node:test";

import { createGmmgraspClient, isProblem, makePose, type Problem, type Schemas } from "../src/index.js";
import { allOperations, seen, validateAnswers } from "./contract.js";

const BASE_URL = process.env.GMMGRASP_URL ?? "http://127.0.0.1:8000";
const apiKey = process.env.GMMGRASP_API_KEY || undefined;
const client = createGmmgraspClient(BASE_URL, apiKey ? { apiKey } : {});
client.use(validateAnswers);
const robot = { params: { path: { robot: "panda" } } } as const;

const DOWN = { x: 1, y: 0, z: 0, w: 0 }; // TCP z axis pointing down
// The README's payloads, as written there (typed: a field the contract lacks fails to compile).
const graspsBody: Schemas["GraspsRequest"] = {
  object_pose: { position: { x: 0.5, y: 0.0, z: 0.2 }, orientation: { x: 0, y: 0, z: 0, w: 1 } },
  object: { type: "cylinder", radius: 0.033, height: 0.115 },
  n: 10,
  seed: 1,
};
const planBody: Schemas["PlanRequest"] = {
  object_pose: { position: { x: 0.5, y: 0.0, z: 0.2 }, orientation: { x: 0, y: 0, z: 0, w: 1 } },
  object: { type: "cylinder", radius: 0.033, height: 0.115 },
  obstacles: [
    {
      type: "box",
      name: "table",
      pose: { position: { x: 0.5, y: 0.0, z: 0.1 }, orientation: { x: 0, y: 0, z: 0, w: 1 } },
      size: { x: 0.6, y: 1.0, z: 0.085 },
    },
  ],
};
const motionBody: Schemas["MotionRequest"] = {
  start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785],
  goal: { type: "joints", positions: [0.3, 0.2, 0.0, -2.0, 0.0, 2.2, 1.1] },
  obstacles: [
    {
      type: "sphere",
      name: "ball",
      pose: { position: { x: 0.3, y: 0.4, z: 0.4 }, orientation: { x: 0, y: 0, z: 0, w: 1 } },
      radius: 0.05,
    },
  ],
};

describe("robots", () => {
  test("list and one robot", async () => {
    const list = await client.GET("/v1/robots");
    assert.ok(list.data, JSON.stringify(list.error));
    assert.ok(list.data.robots.some((r) => r.name === "panda"));
    const info = await client.GET("/v1/robots/{robot}", robot);
    assert.ok(info.data);
    assert.equal(info.data.dof, 7);
    assert.equal(info.data.joint_names.length, info.data.joints.length);
  });

  test("an unknown robot is a 404 problem listing the valid names", async () => {
    const { data, error, response } = await client.GET("/v1/robots/{robot}", {
      params: { path: { robot: "no_such_robot" } },
    });
    assert.equal(data, undefined);
    assert.equal(response.status, 404);
    assert.ok(error && isProblem(error));
    assert.equal(error.code, "unknown-robot");
    assert.ok(Array.isArray(error.valid) && error.valid.includes("panda"));
  });
});

describe("robot model and table (the viewer's data)", () => {
  test("the URDF, one mesh it references, and the table's voxels", async () => {
    const urdf = await client.GET("/v1/robots/{robot}/model/urdf", { ...robot, parseAs: "text" });
    assert.ok(urdf.data?.includes("<robot"), String(urdf.error));
    const mesh = /filename="package:\/\/([^"]+)"/.exec(urdf.data ?? "")?.[1];
    assert.ok(mesh, "the panda URDF references meshes");
    const file = await client.GET("/v1/robots/{robot}/model/files/{path}", {
      params: { path: { robot: "panda", path: mesh } },
      parseAs: "arrayBuffer",
    });
    assert.ok(file.data && file.data.byteLength > 100, `${mesh}: ${JSON.stringify(file.error)}`);
    const voxels = await client.GET("/v1/robots/{robot}/voxels", robot);
    assert.ok(voxels.data, JSON.stringify(voxels.error));
    assert.equal(voxels.data.voxels.length, voxels.data.r_v.length);
  });
});

describe("queries", () => {
  test("reachability of a batch", async () => {
    const poses = [makePose(0.5, 0.0, 0.3, DOWN), makePose(3.0, 0.0, 0.3, DOWN)];
    const { data, error } = await client.POST("/v1/robots/{robot}/reachability", { ...robot, body: { poses } });
    assert.ok(data, JSON.stringify(error));
    assert.equal(data.probability.length, 2);
    assert.deepEqual(data.in_workspace, [true, false]);
    assert.ok(data.probability[0]! > 0 && data.probability[1] === 0);
  });

  test("grasps for the README's can", async () => {
    const { data, error } = await client.POST("/v1/robots/{robot}/grasps", { ...robot, body: graspsBody });
    assert.ok(data, JSON.stringify(error));
    assert.equal(data.grasps.length, 10);
    assert.equal(data.sampler, "gmm");
  });

  test("IK for one pose", async () => {
    const body: Schemas["IKRequest"] = { pose: makePose(0.5, 0.0, 0.3, DOWN), random_seed: 0 };
    const { data, error } = await client.POST("/v1/robots/{robot}/ik", { ...robot, body });
    assert.ok(data, JSON.stringify(error));
    assert.equal(data.success, true);
    assert.equal(data.positions.length, 7);
    assert.ok(data.position_error < 1e-3);
  });
});

describe("planning", () => {
  test("the README's plan", async () => {
    const { data, error } = await client.POST("/v1/robots/{robot}/plan", { ...robot, body: planBody });
    assert.ok(data, JSON.stringify(error));
    assert.equal(data.success, true, data.message);
    assert.ok(data.trajectory && data.trajectory.points.length >= 2);
    const last = data.trajectory.points.at(-1)!;
    assert.deepEqual(last.velocities.map(Math.abs), last.velocities.map(() => 0));
  });

  test("the README's joint motion", async () => {
    const { data, error } = await client.POST("/v1/robots/{robot}/motion", { ...robot, body: motionBody });
    assert.ok(data, JSON.stringify(error));
    assert.equal(data.success, true, data.message);
    assert.equal(data.trajectory?.joint_names.length, 7);
  });

  test("a pose motion", async () => {
    const body: Schemas["MotionRequest"] = {
      goal: { type: "pose", pose: makePose(0.5, 0.1, 0.3, DOWN), position_tolerance: 0.002 },
      options: { time_budget: 2.0 },
    };
    const { data, error } = await client.POST("/v1/robots/{robot}/motion", { ...robot, body });
    assert.ok(data, JSON.stringify(error));
    assert.equal(data.success, true, data.message);
  });
});

describe("base placement", () => {
  test("where to stand to grasp a can on a table", async () => {
    const identity = { x: 0, y: 0, z: 0, w: 1 };
    const body: Schemas["BasePlacementRequest"] = {
      object_pose: { position: { x: 0.0, y: 0.0, z: 0.8085 }, orientation: identity },
      object: { type: "cylinder", radius: 0.033, height: 0.115 },
      region: { type: "box", x: { lower: -1.5, upper: 1.5 }, y: { lower: -1.5, upper: 1.5 } },
      floor_obstacles: [
        {
          type: "box",
          name: "table",
          pose: { position: { x: 0.2, y: 0.0, z: 0.375 }, orientation: identity },
          size: { x: 0.6, y: 1.0, z: 0.75 },
        },
      ],
    };
    const { data, error } = await client.POST("/v1/robots/{robot}/base-placement", { ...robot, body });
    assert.ok(data, JSON.stringify(error));
    assert.equal(data.success, true, data.message);
    assert.ok(data.placements.length >= 1);
  });
});

describe("problems", () => {
  test("a validation problem narrows to its issues", async () => {
    const body = { poses: [{ position: { x: 0.5, y: 0, z: 0.3 }, orientation: { x: 0, y: 0, z: 0, w: 0 } }] };
    const { data, error, response } = await client.POST("/v1/robots/{robot}/reachability", { ...robot, body });
    assert.equal(data, undefined);
    assert.equal(response.status, 422);
    assert.ok(error);
    const problem: Problem = error;
    // @ts-expect-error `errors` is optional: absent unless the problem is a validation failure
    assert.throws(() => problem.errors.map((e) => e.pointer));
    if (problem.errors != null) assert.ok(problem.errors.every((e) => typeof e.pointer === "string"));
    assert.equal(problem.field, "/poses/0/orientation");
  });

  test("strict types: a boolean is not a number", async () => {
    const pose = { position: { x: 0.5, y: 0.0, z: true }, orientation: DOWN };
    const { error, response } = await client.POST("/v1/robots/{robot}/reachability", {
      ...robot,
      // @ts-expect-error the generated types refuse it too
      body: { poses: [pose] },
    });
    assert.equal(response.status, 422);
    assert.deepEqual(
      error?.errors?.map((e) => e.pointer),
      ["/poses/0/position/z"],
    );
  });

  test("over a bound is a 413 naming it", async () => {
    const body: Schemas["GraspsRequest"] = { ...graspsBody, n: 1_000_000 };
    const { error, response } = await client.POST("/v1/robots/{robot}/grasps", { ...robot, body });
    assert.equal(response.status, 413);
    assert.equal(error?.bound, "max_grasps");
  });

  test("a body not sent as JSON is a 415", async () => {
    const { error, response } = await client.POST("/v1/robots/{robot}/ik", {
      ...robot,
      body: { pose: makePose(0.5, 0.0, 0.3, DOWN) },
      bodySerializer: (b: unknown) => JSON.stringify(b),
      headers: { "Content-Type": "text/plain" },
    });
    assert.equal(response.status, 415);
    assert.equal(error?.code, "unsupported-media-type");
  });
});

describe("health", () => {
  test("livez, readyz, metrics", async () => {
    assert.equal((await client.GET("/livez")).data?.status, "ok");
    assert.equal((await client.GET("/readyz")).data?.status, "ok");
    const metrics = await client.GET("/metrics", { parseAs: "text" });
    assert.ok(metrics.data?.includes("# TYPE"));
  });
});

after(() => {
  const answered = new Set(seen.filter((s) => s.status < 300).map((s) => s.operationId));
  const missing = allOperations().filter((id) => !answered.has(id));
  assert.deepEqual(missing, [], `operations of openapi.yaml never answered 2xx here: add calls to this file`);
  assert.ok(seen.length >= allOperations().length);
});

describe("the answer check itself", () => {
  const call = (body: unknown, status = 200, type = "application/json") =>
    validateAnswers.onResponse!({
      request: new Request(`${BASE_URL}/v1/robots/panda/ik`, { method: "POST" }),
      response: new Response(JSON.stringify(body), { status, headers: { "content-type": type } }),
      schemaPath: "/v1/robots/{robot}/ik",
      params: {},
      id: "self-check",
      options: {} as never,
    });

  test("refuses a body, a status or a media type the document does not declare", async () => {
    await assert.rejects(async () => call({ success: "yes" }), /solve_ik 200/);
    await assert.rejects(async () => call({}, 418), /status 418 is not declared/);
    await assert.rejects(async () => call({}, 200, "text/html"), /content type text\/html/);
    const n = seen.length;
    await call({ type: "about:blank", title: "t", status: 404, detail: "d", code: "c" }, 404, "application/problem+json");
    assert.equal(seen.length, n + 1);
    seen.pop(); // not a real answer
  });
});

test("the README's TypeScript example runs as written", async () => {
  const logged: unknown[][] = [];
  const log = console.log;
  console.log = (...args: unknown[]) => void logged.push(args);
  try {
    await import("../examples/readme.js");
  } finally {
    console.log = log;
  }
  assert.equal(logged.length, 1);
  const [probability, inWorkspace] = logged[0] as [number[], boolean[]];
  assert.ok(probability[0]! > 0 && inWorkspace[0] === true);
});
