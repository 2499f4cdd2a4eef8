# sources of ladle/analysis are added here
