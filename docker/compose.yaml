# gmmgrasp deployment: a Zenoh router, service replicas (Zenoh clients of the router) behind an nginx
# reverse proxy, and on demand a table-build worker, a Ray cluster and the integration tests.
#
#   docker compose -f docker/compose.yaml up --wait                      # router + 2 replicas + proxy
#   docker compose -f docker/compose.yaml up --wait --scale gmmgrasp=4   # more replicas
#   docker compose -f docker/compose.yaml --profile tests run --rm tests # integration suite
#   docker compose -f docker/compose.yaml --profile worker run --rm worker --robot panda --out /data/tables/panda.npz
#   docker compose -f docker/compose.yaml --profile cluster up --wait    # Ray head + workers, then ray-build
name: gmmgrasp

x-image: &image
  build:
    context: ..
    dockerfile: docker/Dockerfile
    target: service
  image: gmmgrasp:latest

services:
  zenoh-router:
    image: eclipse/zenoh:1.10.2
    command: ["-c", "/zenoh/router.json5"]
    volumes:
      - ./zenoh-router.json5:/zenoh/router.json5:ro
    ports:
      - "7447:7447"
    healthcheck:
      # the image is alpine: busybox nc checks that the router accepts connections
      test: ["CMD-SHELL", "nc -z 127.0.0.1 7447"]
      interval: 5s
      timeout: 3s
      retries: 10

  gmmgrasp:
    <<: *image
    deploy:
      replicas: 2
    environment:
      GMMGRASP_ZENOH_MODE: client
      GMMGRASP_ZENOH_CONNECT: tcp/zenoh-router:7447
      GMMGRASP_ZENOH_LISTEN: "[]"
      GMMGRASP_HOST: 0.0.0.0
      GMMGRASP_PORT: "8000"
    depends_on:
      zenoh-router:
        condition: service_healthy
    healthcheck:
      test: ["CMD", "python", "-c", "import sys, urllib.request; sys.exit(0 if urllib.request.urlopen('http://127.0.0.1:8000/readyz', timeout=2).status == 200 else 1)"]
      interval: 10s
      timeout: 3s
      start_period: 60s
      retries: 3

  proxy:
    image: nginx:1.27-alpine
    volumes:
      - ./nginx.conf:/etc/nginx/nginx.conf:ro
    ports:
      - "8080:80"
    depends_on:
      gmmgrasp:
        condition: service_healthy
    healthcheck:
      test: ["CMD-SHELL", "wget -q -O /dev/null http://127.0.0.1/readyz"]
      interval: 5s
      timeout: 3s
      retries: 10

  worker:
    profiles: ["worker"]
    build:
      context: ..
      dockerfile: docker/Dockerfile
      target: worker
    image: gmmgrasp-worker:latest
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
    profiles: ["cluster"]
    image: gmmgrasp-worker:latest
    entrypoint: ["ray", "start", "--head", "--block", "--port=6379", "--dashboard-host=0.0.0.0", "--num-cpus=1"]
    command: []
    volumes:
      - tables:/data/tables
    healthcheck:
      test: ["CMD", "ray", "status", "--address", "127.0.0.1:6379"]
      interval: 10s
      timeout: 10s
      start_period: 30s
      retries: 5

  ray-worker:
    profiles: ["cluster"]
    image: gmmgrasp-worker:latest
    deploy:
      replicas: 2
    entrypoint: ["ray", "start", "--block", "--address=ray-head:6379"]
    command: []
    depends_on:
      ray-head:
        condition: service_healthy
    healthcheck:
      test: ["CMD", "ray", "status", "--address", "ray-head:6379"]
      interval: 10s
      timeout: 10s
      start_period: 30s
      retries: 5

  ray-build:
    profiles: ["cluster"]
    image: gmmgrasp-worker:latest
    volumes:
      - tables:/data/tables
    command: ["--robot", "panda", "--ray-address", "ray-head:6379", "--out", "/data/tables/panda.npz"]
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
    environment:
      GMMGRASP_URL: http://proxy
      GMMGRASP_ZENOH_CONNECT: tcp/zenoh-router:7447
    depends_on:
      proxy:
        condition: service_healthy
    healthcheck:
      # a one-shot job: healthy once its interpreter and the generated client import
      test: ["CMD", "python", "-c", "import gmmgrasp_client"]
      interval: 30s
      timeout: 10s
      retries: 3

volumes:
  tables:
