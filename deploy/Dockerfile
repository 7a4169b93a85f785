# One image for every service: `docker run smmp python -m services.<name>` (or `smmp ...`).
# Stage 1 builds the wheel from the checkout; stage 2 installs only that wheel, every
# dependency pinned by constraints.txt, so no source tree shadows the installed package.
# The install steps are deploy/install.sh's; tests/test_wheel.py runs the same steps.
FROM python:3.11-slim AS wheel
ENV PIP_NO_CACHE_DIR=1 PIP_DISABLE_PIP_VERSION_CHECK=1
WORKDIR /src
COPY pyproject.toml setup.py README.md constraints.txt ./
COPY schemas ./schemas
COPY services ./services
COPY robots ./robots
COPY pddl ./pddl
COPY deploy/install.sh ./deploy/install.sh
RUN sh deploy/install.sh wheel /src /dist

FROM python:3.11-slim
ENV PYTHONDONTWRITEBYTECODE=1 PYTHONUNBUFFERED=1 PIP_NO_CACHE_DIR=1 \
    PIP_DISABLE_PIP_VERSION_CHECK=1
# gcc compiles the MPC's linearization once (cached under SMMP_CACHE_DIR), and BLASFEO
RUN apt-get update && apt-get install -y --no-install-recommends gcc libc6-dev \
    && rm -rf /var/lib/apt/lists/*
COPY --from=wheel /dist /dist
COPY --from=wheel /src/constraints.txt /src/deploy/install.sh /tmp/
RUN sh /tmp/install.sh install /dist /tmp/constraints.txt && rm -rf /dist
# BLASFEO's AVX2 kernels under the MPC's HPIPM, where the build host has them (the services
# check the CPU they run on before using them: services/mpc/blasfeo.py)
COPY third_party/blasfeo /tmp/blasfeo
RUN sh /tmp/install.sh blasfeo /tmp/blasfeo && rm -rf /tmp/blasfeo
RUN useradd --create-home --uid 1000 smmp && mkdir -p /data /cache \
    && chown smmp:smmp /data /cache
USER smmp
WORKDIR /data
ENV SMMP_ZENOH_MODE=client SMMP_DATA_DIR=/data SMMP_CACHE_DIR=/cache
VOLUME ["/data", "/cache"]
CMD ["smmp", "--help"]
