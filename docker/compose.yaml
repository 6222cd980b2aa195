# gmmgrasp deployment: a Zenoh router, service replicas (Zenoh clients of the router) behind an nginx
# reverse proxy, and on demand a table-build worker, a Ray cluster and the integration tests.
# Run from the repository root (docs/DEPLOYING.md has the details):
#
#   docker compose -f docker/compose.yaml up --wait                      # router + 2 replicas + proxy
#   docker compose -f docker/compose.yaml up --wait --scale gmmgrasp=4   # more replicas
#   docker compose -f docker/compose.yaml --profile tests run --rm tests # integration suite
#   docker compose -f docker/compose.yaml --profile worker run --rm worker --robot panda --out /data/tables/panda.npz
#   docker compose -f docker/compose.yaml --profile cluster up --wait ray-head ray-worker
#   docker compose -f docker/compose.yaml --profile cluster run --rm ray-build
#
# Tables: the replicas read GMMGRASP_TABLES_DIR=/opt/gmmgrasp/tables from the named volume `tables`,
# which Docker seeds with the image's shipped tables the first time it is mounted there. The worker
# and the Ray build write into the same volume (at /data/tables); restart the replicas to load them.
#
# Secured by default: HTTP needs API keys, and the Zenoh router (docker/zenoh-router.secure.json5)
# speaks TLS only, with user/password authentication and access control. The secret files it all
# reads are made once, before the first `up`:  python scripts/make_secrets.py  (docker/secrets/).
# scripts/container_test.sh runs this topology with `docker run` where no compose can (host network).
name: gmmgrasp

x-service-build: &service-build
  context: ..
  dockerfile: docker/Dockerfile
  target: service

x-worker-image: &worker-image
  build:
    context: ..
    dockerfile: docker/Dockerfile
    target: worker
  image: gmmgrasp-worker:latest

services:
  zenoh-router:
    image: eclipse/zenoh:1.10.2
    command: ["-c", "/zenoh/router.json5"]
    volumes:
      # TLS + usrpwd + ACL; docker/zenoh-router.json5 is the open alternative (plain TCP, no auth)
      - ./zenoh-router.secure.json5:/zenoh/router.json5:ro
    secrets:
      - zenoh_router_cert
      - zenoh_router_key
      - zenoh_credentials
    ports:
      - "7447:7447"  # robots connect here: tls/<host>:7447, with the CA certificate and a user/password
    restart: unless-stopped
    healthcheck:
      # the image is alpine: busybox nc checks that the router accepts TCP connections
      test: ["CMD-SHELL", "nc -z 127.0.0.1 7447"]
      interval: 5s
      timeout: 3s
      retries: 10

  gmmgrasp:
    build: *service-build
    image: gmmgrasp:latest
    deploy:
      replicas: 2
    environment:
      GMMGRASP_ZENOH_MODE: client
      GMMGRASP_ZENOH_CONNECT: tls/zenoh-router:7447
      GMMGRASP_ZENOH_LISTEN: "[]"  # clients do not listen; the router is the only way in
      GMMGRASP_ZENOH_TLS_ROOT_CA: /run/secrets/zenoh_ca
      GMMGRASP_ZENOH_USERNAME: gmmgrasp  # its password, GMMGRASP_ZENOH_PASSWORD, from the env file
      GMMGRASP_HOST: 0.0.0.0
      GMMGRASP_PORT: "8000"
      GMMGRASP_TABLES_DIR: /opt/gmmgrasp/tables
      # HTTP API keys are required (the image sets GMMGRASP_AUTH__REQUIRED=true); their key lines
      # (sha256 hashes, from `gmmgrasp keys create`) come from the secret file docker/secrets/api_keys
      GMMGRASP_AUTH__KEYS_FILE: /run/secrets/api_keys
    env_file: ./secrets/zenoh.env
    secrets:
      - api_keys
      - zenoh_ca
    volumes:
      - tables:/opt/gmmgrasp/tables
    depends_on:
      zenoh-router:
        condition: service_healthy
    restart: unless-stopped
    healthcheck:
      test: ["CMD", "python", "/opt/gmmgrasp/docker/service_health.py"]
      interval: 10s
      timeout: 3s
      start_period: 120s  # a cold start compiles the numba kernels the image could not cache
      retries: 3

  proxy:
    image: nginx:1.28-alpine  # >= 1.27.3: `server ... resolve` follows --scale without a reload
    volumes:
      - ./nginx.conf:/etc/nginx/nginx.conf:ro
    ports:
      - "8080:80"
    depends_on:
      gmmgrasp:
        condition: service_healthy
    restart: unless-stopped
    healthcheck:
      test: ["CMD-SHELL", "wget -q -O /dev/null http://127.0.0.1/readyz"]
      interval: 5s
      timeout: 3s
      retries: 10

  worker:
    <<: *worker-image
    profiles: ["worker"]
    volumes:
      - tables:/data/tables
    command: ["--robot", "panda", "--out", "/data/tables/panda.npz"]
    healthcheck:
      # healthy while the build makes progress: a chunk checkpoint written within the last 15 minutes
      test: ["CMD", "python", "/opt/gmmgrasp/docker/worker_health.py", "/data/tables"]
      interval: 60s
      timeout: 5s
      start_period: 120s
      retries: 3

  ray-head:
    <<: *worker-image
    profiles: ["cluster"]
    entrypoint:
      - ray
      - start
      - --head
      - --block
      - --port=6379
      - --dashboard-host=0.0.0.0  # inside the container: the ray network and the loopback-published port
      - --num-cpus=1
      - --disable-usage-stats
    command: []
    ports:
      # Ray's dashboard and job API run any code they are sent: published on the host's loopback only
      # (ray job submit --address http://127.0.0.1:8265 on the Docker host, or an SSH tunnel to it)
      - "127.0.0.1:8265:8265"
    networks: [ray]
    shm_size: "1gb"  # Ray's object store lives in /dev/shm (Docker's default is 64 MB)
    volumes:
      - tables:/data/tables  # for `ray job submit` builds, which run on the head
    healthcheck:
      # no --address: the address `ray start` recorded in this container
      test: ["CMD", "ray", "status"]
      interval: 10s
      timeout: 10s
      start_period: 30s
      retries: 5

  ray-worker:
    <<: *worker-image
    profiles: ["cluster"]
    deploy:
      replicas: 2
    entrypoint: ["ray", "start", "--block", "--address=ray-head:6379", "--disable-usage-stats"]
    command: []
    shm_size: "1gb"
    networks: [ray]
    depends_on:
      ray-head:
        condition: service_healthy
    healthcheck:
      test: ["CMD", "ray", "status"]
      interval: 10s
      timeout: 10s
      start_period: 30s
      retries: 5

  ray-build:
    <<: *worker-image
    profiles: ["cluster"]
    # A Ray driver must run on a node of the cluster (ray.init finds its local raylet), so this
    # container joins with no CPUs of its own, then runs the same `--ray-address` build CI tests.
    entrypoint:
      - sh
      - -c
      - ray start --address=ray-head:6379 --num-cpus=0 --disable-usage-stats && exec gmmgrasp build-table "$$@"
      - ray-build
    command: ["--robot", "panda", "--ray-address", "ray-head:6379", "--out", "/data/tables/panda.npz"]
    shm_size: "1gb"
    networks: [ray]
    volumes:
      - tables:/data/tables
    depends_on:
      ray-worker:
        condition: service_healthy
    healthcheck:
      test: ["CMD", "python", "/opt/gmmgrasp/docker/worker_health.py", "/data/tables"]
      interval: 60s
      timeout: 5s
      start_period: 120s
      retries: 3

  tests:
    profiles: ["tests"]
    build:
      context: ..
      dockerfile: docker/Dockerfile
      target: tests
    image: gmmgrasp-tests:latest
    # no command/entrypoint here: the image's ENTRYPOINT is the command scripts/local_deploy.py runs
    environment:
      GMMGRASP_URL: http://proxy
      GMMGRASP_ZENOH_CONNECT: tls/zenoh-router:7447
      GMMGRASP_ZENOH_TLS_ROOT_CA: /run/secrets/zenoh_ca
      GMMGRASP_ZENOH_USERNAME: gmmgrasp-tests  # the router's `tests` subject; password from the env file
      GMMGRASP_API_KEY_FILE: /run/secrets/tests_api_key  # the suite sends it as a bearer key
    env_file: ./secrets/zenoh_tests.env
    secrets:
      - tests_api_key
      - zenoh_ca
    depends_on:
      proxy:
        condition: service_healthy
      zenoh-router:
        condition: service_healthy
    healthcheck:
      # a one-shot job: healthy once its interpreter and the generated client import
      test: ["CMD", "python", "-c", "import gmmgrasp_client"]
      interval: 30s
      timeout: 10s
      retries: 3

volumes:
  tables:

networks:
  # The Ray cluster's own network: its dashboard/job API and GCS port are not reachable from the
  # replicas, the proxy or the router (the default network), and nothing of it is published but the
  # dashboard on the host's loopback.
  ray: {}

secrets:
  # Made by `python scripts/make_secrets.py` (kept out of git and of the build context):
  api_keys:
    file: ./secrets/api_keys  # HTTP key lines (sha256 hashes), one per client; add with `gmmgrasp keys create`
  tests_api_key:
    file: ./secrets/tests_api_key  # the plain key of the `tests` profile
  zenoh_ca:
    file: ./secrets/zenoh_ca.pem  # the CA that signed the router's certificate (public)
  zenoh_router_cert:
    file: ./secrets/zenoh_router.pem
  zenoh_router_key:
    file: ./secrets/zenoh_router.key
  zenoh_credentials:
    file: ./secrets/zenoh_credentials  # user:password lines: gmmgrasp, gmmgrasp-tests, panda-agent
