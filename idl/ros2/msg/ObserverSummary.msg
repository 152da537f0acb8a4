# The report of a finished run, report.json as text (ethoarena::sst::ObserverSummary, topic
# /ethoarena/sst/observer/summary, latched).
uint64 steps
float64 duration
string report_json
