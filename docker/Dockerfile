# intent on Debian 12. Build from the repository root:
#   docker build -f docker/Dockerfile -t intent:latest .
# The build stage runs the project's own scripts/setup.sh and the same CMake configure and build
# as scripts/test.sh (CI), so what is built here is what the tests pass on
# (tests/docker/check_dockerfile.py keeps the two in step). The runtime stage holds only the
# programs, web/, server/sites and the Debian runtime packages of their shared libraries.

FROM debian:bookworm AS build
WORKDIR /src
# The package layer is cached until setup.sh changes.
COPY scripts/setup.sh scripts/setup.sh
RUN ./scripts/setup.sh && rm -rf /var/lib/apt/lists/*
COPY . .
RUN cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release \
 && cmake --build build -j "$(nproc)"
# docker build --build-arg RUN_TESTS=1 also runs the Release tests, as CI does.
ARG RUN_TESTS=0
RUN if [ "$RUN_TESTS" = 1 ]; then ctest --test-dir build -j "$(nproc)" --output-on-failure --timeout 600; fi
# The programs a site runs; the DDS ones (issue 6) are taken when this tree builds them.
ARG PROGRAMS="intentd intentctl intent-camera intent-youbot-sim intent-sim intent-eval"
RUN mkdir -p /out/bin \
 && for p in $PROGRAMS; do \
      if [ -x "build/bin/$p" ]; then cp "build/bin/$p" /out/bin/; else echo "note: $p is not built by this tree"; fi; \
    done \
 && test -x /out/bin/intentd \
 && docker/runtime-packages.sh /out/bin/* > /out/runtime-packages.txt \
 && cat /out/runtime-packages.txt

FROM debian:bookworm-slim AS runtime
COPY --from=build /out/runtime-packages.txt /tmp/runtime-packages.txt
RUN apt-get update -q \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
      $(cat /tmp/runtime-packages.txt) curl ca-certificates \
 && rm -rf /var/lib/apt/lists/* /tmp/runtime-packages.txt \
 && useradd --system --no-create-home --shell /usr/sbin/nologin intent
WORKDIR /opt/intent
COPY --from=build /out/bin/ /opt/intent/bin/
COPY --from=build /src/web/ /opt/intent/web/
COPY --from=build /src/server/sites/ /opt/intent/server/sites/
COPY --from=build /src/docker/cyclonedds.xml /etc/intent/cyclonedds.xml
ENV PATH=/opt/intent/bin:$PATH \
    CYCLONEDDS_URI=file:///etc/intent/cyclonedds.xml
USER intent
EXPOSE 8080
HEALTHCHECK --interval=10s --timeout=3s --start-period=10s --retries=3 \
  CMD curl -fsS http://127.0.0.1:8080/v1/health || exit 1
# intentd listens on loopback unless told otherwise; in a container it must take the network.
CMD ["intentd", "--demo", "--bind", "0.0.0.0", "--port", "8080"]
