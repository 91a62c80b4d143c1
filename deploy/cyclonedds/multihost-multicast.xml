<?xml version="1.0" encoding="UTF-8"?>
<!--
  multihost-multicast.xml - Cyclone DDS 0.10 configuration for a federation
  spread over several hosts of one network that carries multicast (one LAN
  or VLAN, switches that flood or snoop IGMP properly).

      export LCAC_IFACE=eth0      # the interface the federation's network is on
      export CYCLONEDDS_URI=file:///opt/lcac/deploy/cyclonedds/multihost-multicast.xml

  One named interface, so a machine with several (a management network, a
  docker bridge, Wi-Fi) does not send the federation's traffic, or announce
  itself, on the wrong one.  Cyclone expands ${LCAC_IFACE} from the
  environment when it reads this file; the ":?" form makes a participant
  refuse to start, naming the variable, when it is not set (a silent
  fallback to another interface would split the federation).

  Discovery (SPDP) and data both go by multicast (239.255.0.1, the DDSI
  default); readers on one host share one multicast copy of each sample.
  The domain id maps to the UDP ports (7400 + 250 x domain + ...): open them
  in the firewall, and keep the exercise's domain apart from other DDS users.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="${LCAC_IFACE:?set LCAC_IFACE to the federation network's interface}"/>
      </Interfaces>
      <AllowMulticast>true</AllowMulticast>
    </General>
    <Discovery>
      <!-- a host's participants announce themselves every 5 s instead of 30
           s, so a host that misses an announcement (or joins late) learns
           of the others soon; at a few hundred bytes each it costs nothing -->
      <SPDPInterval>5 s</SPDPInterval>
    </Discovery>
  </Domain>
</CycloneDDS>
