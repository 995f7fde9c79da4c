"""What the master still sends to nodes that have gone."""
import threading
import time
from urllib.parse import urlparse
from xmlrpc.server import SimpleXMLRPCServer

import rospy


def param_updates_to(uris, wait=3.0):
    """Listen on the ports of `uris` (nodes that have exited), change a parameter, and
    return [(node, key)] of the paramUpdate calls the master made to them: a node that left
    a parameter subscription behind gets one for every parameter change, on a port another
    process may have by now. Returns (calls, number of ports listened on)."""
    calls, servers = [], []
    for node, uri in uris.items():
        try:
            server = SimpleXMLRPCServer(("localhost", urlparse(uri).port), logRequests=False)
        except OSError:  # the port is in use again already
            continue

        def update(caller, key, value, node=node):
            calls.append((node, key))
            return [1, "", 0]

        server.register_function(update, "paramUpdate")
        threading.Thread(target=server.serve_forever, daemon=True).start()
        servers.append(server)
    rospy.set_param(rospy.get_name() + "/probe", time.time())
    time.sleep(wait)
    for server in servers:
        server.shutdown()
        server.server_close()
    return calls, len(servers)
