# An insecure, anxious dog: nervous, wary of the stranger, strongly attached (clings to the owner).
name        anxious-insecure
description Insecure anxious dog: passive and stressed without the owner, runs in circles
anxiety     0.9
acceptance  0.4
attachment  0.8
