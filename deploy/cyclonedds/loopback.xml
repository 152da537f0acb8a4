<?xml version="1.0" encoding="UTF-8"?>
<!-- The default of every ethoarena process when CYCLONEDDS_URI is not set (runtime::default_dds_config).
     Loopback only: tests and single-host demos. multicast="true" matters: without it Cyclone falls back
     to unicast on lo and the 10th process on a host fails to start. The interface is pinned so nothing
     leaves the machine. LeaseDuration 10 s: DDS keeps a silent peer (paused, overloaded) at least as
     long as our own rule does (dead after five heartbeat periods, docs/safety.md); a killed process is
     noticed by its heartbeat and by the launcher, not by this lease.
     AllowMulticast spdp: discovery by multicast, user data unicast to each matched reader. With
     "true" every sample of a topic with several readers went to every participant of the domain
     (the launcher's, components that do not read the topic), waking each one's receive thread;
     docs/runtime.md, "One lock-step tick on the wire", and docs/perf.md have the numbers. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" multicast="true"/>
      </Interfaces>
      <AllowMulticast>spdp</AllowMulticast>
    </General>
    <Discovery>
      <LeaseDuration>10s</LeaseDuration>
    </Discovery>
  </Domain>
</CycloneDDS>
