# `make up`: the Zenoh router and one container per service (one image for all).
# The router is the eclipse/zenoh release that matches the Python library (eclipse-zenoh 1.10.x).
# Secrets come from the environment or deploy/.env (see deploy/.env.example). Nothing listens
# beyond this machine unless asked: the router and the gateway publish on 127.0.0.1 (set
# SMMP_ROUTER_BIND / SMMP_GATEWAY_BIND to open them), the router admits only sessions with the
# stack's credentials, and its REST plugin is off (add "--rest-http-port", "127.0.0.1:8000" to
# its command to debug; it bypasses the gateway's token).
name: smmp
x-service: &service
  image: smmp:latest
  build: {context: .., dockerfile: deploy/Dockerfile}
  init: true        # a real PID 1: signals reach the service, zombies are reaped
  restart: unless-stopped
  depends_on: [zenoh]
  environment: &env
    SMMP_ZENOH_MODE: client
    SMMP_ZENOH_CONNECT: '["tcp/zenoh:7447"]'
    SMMP_ZENOH_USER: ${SMMP_ZENOH_USER:-smmp}
    SMMP_ZENOH_PASSWORD: ${SMMP_ZENOH_PASSWORD:?set SMMP_ZENOH_PASSWORD (see deploy/.env.example)}
    SMMP_SCENE: ${SMMP_SCENE:-household}
    SMMP_CLOCK: ${SMMP_CLOCK:-realtime}
  volumes: [smmp-data:/data, smmp-cache:/cache]
configs:
  zenoh_credentials:
    content: "${SMMP_ZENOH_USER:-smmp}:${SMMP_ZENOH_PASSWORD:?set SMMP_ZENOH_PASSWORD}\n"
services:
  zenoh:
    image: eclipse/zenoh:1.10.2
    command: ["--config", "/etc/zenoh/router.json5"]
    volumes: ["./zenoh/router.json5:/etc/zenoh/router.json5:ro"]
    configs: [{source: zenoh_credentials, target: /etc/zenoh/credentials, mode: 0400}]
    ports: ["${SMMP_ROUTER_BIND:-127.0.0.1}:7447:7447"]
    restart: unless-stopped
  sim:
    <<: *service
    command: ["python", "-m", "services.sim"]
    healthcheck:
      test: ["CMD", "python", "-m", "services.healthcheck", "sim"]
      interval: 10s
      timeout: 8s
      retries: 3
      start_period: 30s
  perception:
    <<: *service
    command: ["python", "-m", "services.perception"]
    healthcheck:
      test: ["CMD", "python", "-m", "services.healthcheck", "perception"]
      interval: 10s
      timeout: 8s
      retries: 3
      start_period: 30s
  state_validator:
    <<: *service
    command: ["python", "-m", "services.state_validator"]
    healthcheck:
      test: ["CMD", "python", "-m", "services.healthcheck", "state_validator"]
      interval: 10s
      timeout: 8s
      retries: 3
      start_period: 30s
  task_planner:
    <<: *service
    command: ["python", "-m", "services.task_planner"]
    healthcheck:
      test: ["CMD", "python", "-m", "services.healthcheck", "task_planner"]
      interval: 10s
      timeout: 8s
      retries: 3
      start_period: 30s
  motion_planner:
    <<: *service
    command: ["python", "-m", "services.motion_planner"]
    healthcheck:
      test: ["CMD", "python", "-m", "services.healthcheck", "motion_planner"]
      interval: 10s
      timeout: 8s
      retries: 3
      start_period: 30s
  mpc:
    <<: *service
    command: ["python", "-m", "services.mpc"]
    healthcheck:
      test: ["CMD", "python", "-m", "services.healthcheck", "mpc"]
      interval: 10s
      timeout: 8s
      retries: 3
      start_period: 30s
  gateway:
    <<: *service
    command: ["python", "-m", "services.gateway"]
    healthcheck:
      test: ["CMD", "python", "-m", "services.healthcheck", "gateway"]
      interval: 10s
      timeout: 8s
      retries: 3
      start_period: 30s
    environment:
      <<: *env
      SMMP_GATEWAY_HOST: 0.0.0.0
      SMMP_GATEWAY_TOKEN: ${SMMP_GATEWAY_TOKEN:?set a bearer token for the gateway}
    ports: ["${SMMP_GATEWAY_BIND:-127.0.0.1}:8080:8080"]
  recorder:
    <<: *service
    command: ["python", "-m", "services.recorder"]
    healthcheck:
      test: ["CMD", "python", "-m", "services.healthcheck", "recorder"]
      interval: 10s
      timeout: 8s
      retries: 3
      start_period: 30s
volumes:
  smmp-data: {}
  smmp-cache: {}
