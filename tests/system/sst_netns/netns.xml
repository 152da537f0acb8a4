<?xml version="1.0" encoding="UTF-8"?>
<!-- Inside each test namespace: pinned to its veth end (named eth1 in every namespace), multicast
     discovery across the bridge, 2 s lease. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="eth1" multicast="true"/>
      </Interfaces>
      <AllowMulticast>true</AllowMulticast>
    </General>
    <Discovery>
      <LeaseDuration>2s</LeaseDuration>
    </Discovery>
  </Domain>
</CycloneDDS>
