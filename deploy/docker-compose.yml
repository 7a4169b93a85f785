# `make up`: the Zenoh router and one container per service (one image for all).
# The router is the eclipse/zenoh release that matches the Python library (eclipse-zenoh 1.10.x).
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
    SMMP_SCENE: ${SMMP_SCENE:-household}
    SMMP_CLOCK: ${SMMP_CLOCK:-realtime}
  volumes: [smmp-data:/data, smmp-cache:/cache]
services:
  zenoh:
    image: eclipse/zenoh:1.10.2
    command: ["--config", "/etc/zenoh/router.json5", "--rest-http-port", "8000"]
    volumes: ["./zenoh/router.json5:/etc/zenoh/router.json5:ro"]
    ports: ["7447:7447", "8000:8000"]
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
    ports: ["8080:8080"]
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
