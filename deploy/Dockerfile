# ethoarena on Debian 12: the packages of deploy/packages.txt, the whole tree built (Release), the
# binaries and scenes installed in /opt/ethoarena (bin/, scenes/, deploy/launch, deploy/cyclonedds),
# so every component finds its scenes and `ethoarena sst run` its launch file. Build from the
# repository root (deploy/docker-compose.yml does):
#   docker build -f deploy/Dockerfile -t ethoarena .
FROM debian:12

ENV DEBIAN_FRONTEND=noninteractive
COPY deploy/packages.txt /tmp/packages.txt
# docker-compose is for the host (it validates deploy/docker-compose.yml), not for the image.
RUN apt-get update \
 && grep -Ev '^[[:space:]]*(#|$)' /tmp/packages.txt | grep -vx 'docker-compose' \
    | xargs apt-get install -y --no-install-recommends \
 && rm -rf /var/lib/apt/lists/*

COPY . /src
RUN cmake -S /src -B /src/build -DCMAKE_BUILD_TYPE=Release \
 && cmake --build /src/build -j"$(nproc)" \
 && mkdir -p /opt/ethoarena/deploy \
 && cp -a /src/build/bin /opt/ethoarena/bin \
 && cp -a /src/scenes /opt/ethoarena/scenes \
 && cp -a /src/deploy/launch /src/deploy/cyclonedds /opt/ethoarena/deploy/ \
 && rm -rf /src/build

ENV PATH=/opt/ethoarena/bin:$PATH
WORKDIR /out
CMD ["ethoarena", "--help"]
