<?xml version="1.0" encoding="UTF-8"?>
<!-- Add to another config for rendered frames on loopback/LAN (halves frame latency here):
     CYCLONEDDS_URI="file://$PWD/deploy/cyclonedds/loopback.xml,file://$PWD/deploy/cyclonedds/large-frames.xml".
     It selects no interface, so it combines with any of the others. Keep the defaults across a WAN. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <MaxMessageSize>65500B</MaxMessageSize>
      <FragmentSize>64000B</FragmentSize>
    </General>
    <Internal>
      <SocketReceiveBufferSize min="4MB"/>
    </Internal>
  </Domain>
</CycloneDDS>
