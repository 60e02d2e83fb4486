"""The HTTP room: `navplan serve`'s service (serve.py: POST /translate, the API), the web page's
endpoints and files (webui.py, web/), what keeps it reachable under slow and hostile clients
(guard.py: timeouts, the connection limit, the Host check, the log limit), and its worker processes (worker.py): one checks
uploaded maps (check_worker.py), one translates on big inline maps (lane_worker.py). Imports the pipeline, apps/instructions.py and the drawings (draw/); never
the CLI or the ROS node."""
