"""ScenarioRunner's scenario manager: here only its clock (``timer``)."""
