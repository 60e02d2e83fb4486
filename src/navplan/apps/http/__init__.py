"""The HTTP room: `navplan serve`'s service (serve.py: POST /translate, the API), the web page's
endpoints and files (webui.py, web/), and its worker processes (worker.py): one checks
uploaded maps (check_worker.py), one translates on big inline maps (lane_worker.py). Imports the pipeline, apps/instructions.py and the drawings (draw/); never
the CLI or the ROS node."""
