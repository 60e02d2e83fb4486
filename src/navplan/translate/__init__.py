"""What a translation is, on top of the stages: a request checked, a checkpoint read, the
answer's shape, how sure it is (alternatives, calibration), a plan in words, answers across
storeys. navplan.api's Navigator puts them together."""
