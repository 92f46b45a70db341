// In a folder without a row.
#pragma once
