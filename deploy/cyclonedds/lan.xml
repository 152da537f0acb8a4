<?xml version="1.0" encoding="UTF-8"?>
<!-- One LAN with multicast. Pin the interface: set ETHOARENA_IFACE (e.g. eth0, enp3s0) before starting;
     Cyclone expands ${VAR} in configs. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="${ETHOARENA_IFACE}" multicast="true"/>
      </Interfaces>
      <AllowMulticast>true</AllowMulticast>
    </General>
    <Discovery>
      <!-- Longer than five heartbeat periods: a paused peer is not dropped (docs/safety.md). -->
      <LeaseDuration>10s</LeaseDuration>
    </Discovery>
  </Domain>
</CycloneDDS>
