# One image for every service: `docker run smmp python -m services.<name>`.
FROM python:3.11-slim
ENV PYTHONDONTWRITEBYTECODE=1 PYTHONUNBUFFERED=1 PIP_NO_CACHE_DIR=1
RUN apt-get update && apt-get install -y --no-install-recommends gcc libc6-dev \
    && rm -rf /var/lib/apt/lists/*
WORKDIR /app
COPY pyproject.toml README.md ./
COPY schemas ./schemas
COPY services ./services
COPY robots ./robots
COPY pddl ./pddl
RUN pip install --upgrade pip && pip install .
ENV SMMP_ZENOH_MODE=client SMMP_DATA_DIR=/data
VOLUME /data
CMD ["python", "-m", "services", "up", "--help"]
