# SPDX-License-Identifier: Apache-2.0
"""A ROS_DOMAIN_ID of the test's own, so parallel tests and other ROS 2 systems on the machine do
not see each other. Besides multicast discovery (the default of both), each DDS is told to look for
peers on 127.0.0.1: Cyclone DDS through CYCLONEDDS_URI, Fast DDS through an XML profile with
127.0.0.1 as initial peer."""
import os
import tempfile

FASTDDS = ('<?xml version="1.0" encoding="UTF-8" ?><profiles xmlns="http://www.eprosima.com/XMLSchemaRemote">'
           '<participant profile_name="loopback" is_default_profile="true"><rtps><builtin><initialPeersList>'
           '<locator><udpv4><address>127.0.0.1</address></udpv4></locator></initialPeersList></builtin></rtps>'
           '</participant></profiles>')
CYCLONE = ('<CycloneDDS><Domain id="any"><Discovery><Peers><Peer address="127.0.0.1"/></Peers>'
           '<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>'
           '</Discovery></Domain></CycloneDDS>')


def private_domain():
    """(environment, Fast DDS profile file to delete afterwards)."""
    env = dict(os.environ)
    env["ROS_DOMAIN_ID"] = str(20 + os.getpid() % 200)
    env["CYCLONEDDS_URI"] = CYCLONE
    profile = tempfile.NamedTemporaryFile("w", suffix=".xml", delete=False)
    profile.write(FASTDDS)
    profile.close()
    env["FASTRTPS_DEFAULT_PROFILES_FILE"] = profile.name
    return env, profile.name
