<?xml version="1.0" encoding="UTF-8"?>
<!-- The default of every ethoarena process when CYCLONEDDS_URI is not set (runtime::default_dds_config).
     Loopback only: tests and single-host demos. multicast="true" matters: without it Cyclone falls back
     to unicast on lo and the 10th process on a host fails to start. The interface is pinned so nothing
     leaves the machine. LeaseDuration 2 s: a killed process is noticed within ~2 s, not 10 s. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" multicast="true"/>
      </Interfaces>
      <AllowMulticast>true</AllowMulticast>
    </General>
    <Discovery>
      <LeaseDuration>2s</LeaseDuration>
    </Discovery>
  </Domain>
</CycloneDDS>
