<?xml version="1.0" encoding="UTF-8"?>
<!-- No multicast (routed networks, VPNs, most clouds): discovery by a fixed peer list.
     ParticipantIndex auto is required, or two processes never find each other.
     Set ETHOARENA_IFACE and ETHOARENA_PEER1..3 (host names are resolved once at start-up). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="${ETHOARENA_IFACE}"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
      <Peers>
        <Peer Address="${ETHOARENA_PEER1:-localhost}"/>
        <Peer Address="${ETHOARENA_PEER2:-localhost}"/>
        <Peer Address="${ETHOARENA_PEER3:-localhost}"/>
      </Peers>
      <!-- Longer than five heartbeat periods: a paused peer is not dropped (docs/safety.md). -->
      <LeaseDuration>10s</LeaseDuration>
    </Discovery>
  </Domain>
</CycloneDDS>
