import { createGmmgraspClient, makePose } from "gmmgrasp-client";

const client = createGmmgraspClient(process.env.GMMGRASP_URL ?? "http://127.0.0.1:8000");
const down = { x: 1, y: 0, z: 0, w: 0 }; // quaternion (x, y, z, w): the TCP z axis points down
const { data, error } = await client.POST("/v1/robots/{robot}/reachability", {
  params: { path: { robot: "panda" } },
  body: { poses: [makePose(0.5, 0.0, 0.3, down)] },
});
if (error) {
  // an RFC 9457 problem; `errors` (validation issues) is there only for a 422
  const where = error.errors?.map((issue) => issue.pointer).join(", ") ?? "";
  throw new Error(`${error.status} ${error.type}: ${error.detail} ${where}`);
}
console.log(data.probability, data.in_workspace);
